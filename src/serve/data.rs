//! The server's data directory: the host key, the class secret, the roster and each
//! student's progress file. Created on first start, readable by its owner only. Every
//! function here does blocking file I/O: the server calls them off its async threads.
//!
//! ```text
//! DATA/host_ed25519_key   the server's identity (OpenSSH format, 0600)
//! DATA/class-secret       mixed into every student's exercise data (0600)
//! DATA/students.toml      the roster (see `roster`)
//! DATA/progress/ID.toml   each student's progress, in the local tutor's format
//! ```

use std::fs;
use std::io;
use std::path::{Path, PathBuf};

use russh::keys::ssh_key::LineEnding;
use russh::keys::ssh_key::private::Ed25519Keypair;
use russh::keys::{HashAlg, PrivateKey};

use super::roster;
use crate::progress::replace_file;

/// The host key's file name.
const HOST_KEY: &str = "host_ed25519_key";
/// The class secret's file name.
pub const SECRET: &str = "class-secret";
/// The largest host key or secret file read.
const MAX_BYTES: u64 = 1 << 16;

/// The data directory of a server.
#[derive(Debug, Clone)]
pub struct DataDir {
    root: PathBuf,
}

/// `n` random bytes from the system.
fn random_bytes(n: usize) -> io::Result<Vec<u8>> {
    let mut buf = vec![0u8; n];
    let mut filled = 0;
    while filled < n {
        filled +=
            rustix::rand::getrandom(&mut buf[filled..], rustix::rand::GetRandomFlags::empty())?;
    }
    Ok(buf)
}

impl DataDir {
    /// The directory `root`, created if missing (0700, with its missing parents).
    pub fn open(root: &Path) -> io::Result<DataDir> {
        let mut builder = fs::DirBuilder::new();
        builder.recursive(true);
        #[cfg(unix)]
        {
            use std::os::unix::fs::DirBuilderExt;
            builder.mode(0o700);
        }
        builder.create(root)?;
        Ok(DataDir {
            root: root.to_path_buf(),
        })
    }

    /// The directory itself.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// The roster's path.
    pub fn roster(&self) -> PathBuf {
        self.root.join(roster::FILE)
    }

    /// The folder of every student's progress file.
    pub fn progress_dir(&self) -> PathBuf {
        self.root.join("progress")
    }

    /// Where the progress of student `id` (a valid roster id) is kept.
    pub fn progress(&self, id: &str) -> PathBuf {
        self.progress_dir().join(format!("{id}.toml"))
    }

    /// That the directory, the host key and the class secret are private (see
    /// [`private`]); the first that is not is named, with its `chmod`.
    pub fn check_private(&self) -> Result<(), String> {
        private(&self.root, true)?;
        for name in [HOST_KEY, SECRET] {
            let path = self.root.join(name);
            if path.exists() {
                private(&path, false)?;
            }
        }
        Ok(())
    }

    /// The host key, made on first start (ed25519, 0600); true when it was made now.
    pub fn host_key(&self) -> Result<(PrivateKey, bool), String> {
        let path = self.root.join(HOST_KEY);
        match crate::files::read_capped(&path, MAX_BYTES) {
            Ok(bytes) => {
                let key = PrivateKey::from_openssh(&bytes)
                    .map_err(|e| format!("{}: not an OpenSSH private key: {e}", path.display()))?;
                Ok((key, false))
            }
            Err(e) if e.is_not_found() => {
                let seed: [u8; 32] = random_bytes(32)
                    .map_err(|e| format!("no random bytes for a host key: {e}"))?
                    .try_into()
                    .map_err(|_| "no random bytes for a host key".to_string())?;
                let key = PrivateKey::from(Ed25519Keypair::from_seed(&seed));
                let text = key
                    .to_openssh(LineEnding::LF)
                    .map_err(|e| format!("cannot encode the host key: {e}"))?;
                replace_file(&path, text.as_bytes())
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
                Ok((key, true))
            }
            Err(e) => Err(format!("{}: {e}", path.display())),
        }
    }

    /// The class secret, made on first start (32 random bytes written as hex, 0600): the
    /// whole file's bytes are the secret, as for `--class-secret FILE`, so the instructor's
    /// `gimbal exercise --class-secret DATA/class-secret` computes the students' numbers.
    pub fn class_secret(&self) -> Result<Vec<u8>, String> {
        let path = self.root.join(SECRET);
        match crate::files::read_capped(&path, MAX_BYTES) {
            Ok(bytes) if !bytes.is_empty() => Ok(bytes),
            Ok(_) => Err(format!("{} is empty", path.display())),
            Err(e) if e.is_not_found() => {
                let bytes = random_bytes(32).map_err(|e| format!("no random bytes: {e}"))?;
                let hex: String = bytes.iter().map(|b| format!("{b:02x}")).collect();
                let text = format!("{hex}\n").into_bytes();
                replace_file(&path, &text)
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
                Ok(text)
            }
            Err(e) => Err(format!("{}: {e}", path.display())),
        }
    }
}

/// That `path` (a directory when `dir`) is neither readable nor writable by group or
/// others, as OpenSSH holds its keys; else the line that says the `chmod`.
pub fn private(path: &Path, dir: bool) -> Result<(), String> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let meta = fs::metadata(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mode = meta.permissions().mode() & 0o777;
        if mode & 0o077 != 0 {
            let (what, fix) = if dir {
                ("directory", "700")
            } else {
                ("file", "600")
            };
            return Err(format!(
                "{} is a {what} others may read or write (mode {mode:03o}): it holds the lab's secrets; run: chmod {fix} {}",
                path.display(),
                path.display()
            ));
        }
    }
    #[cfg(not(unix))]
    let _ = (path, dir);
    Ok(())
}

/// The fingerprint students check on first connection: `SHA256:…`, as `ssh` shows it.
pub fn fingerprint(key: &PrivateKey) -> String {
    key.public_key().fingerprint(HashAlg::Sha256).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_host_key_and_the_secret_are_made_once_and_kept_private() {
        let dir = tempfile::tempdir().unwrap();
        let data = DataDir::open(&dir.path().join("lab")).unwrap();
        let (key, made) = data.host_key().unwrap();
        assert!(made);
        let (again, made) = data.host_key().unwrap();
        assert!(!made);
        assert_eq!(fingerprint(&key), fingerprint(&again));
        assert!(fingerprint(&key).starts_with("SHA256:"));
        let secret = data.class_secret().unwrap();
        assert_eq!(secret.len(), 65);
        assert_eq!(data.class_secret().unwrap(), secret);
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = |p: PathBuf| fs::metadata(p).unwrap().permissions().mode() & 0o777;
            assert_eq!(mode(data.root().join(HOST_KEY)), 0o600);
            assert_eq!(mode(data.root().join(SECRET)), 0o600);
            assert_eq!(mode(data.root().to_path_buf()), 0o700);
        }
        assert_eq!(data.check_private(), Ok(()));
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let loose =
                |p: &Path, m: u32| fs::set_permissions(p, fs::Permissions::from_mode(m)).unwrap();
            loose(&data.root().join(SECRET), 0o644);
            let why = data.check_private().unwrap_err();
            assert!(
                why.contains("class-secret") && why.contains("chmod 600"),
                "{why}"
            );
            loose(&data.root().join(SECRET), 0o600);
            loose(data.root(), 0o755);
            let why = data.check_private().unwrap_err();
            assert!(why.contains("chmod 700"), "{why}");
            loose(data.root(), 0o700);
        }
        assert_eq!(
            data.progress("kim"),
            data.root().join("progress").join("kim.toml")
        );
    }
}
