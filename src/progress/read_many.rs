//! Reading many progress files at once (`gimbal class` over a class's folder): in
//! parallel on the machine's cores, in the order given, each file only read.

use std::path::PathBuf;

use super::{Progress, read};

/// Each of `paths` read (as [`read`]: never changed), or why it could not be; in the order
/// of `paths`, spread over the available cores.
pub fn read_many(paths: &[PathBuf]) -> Vec<Result<Progress, String>> {
    let workers = std::thread::available_parallelism()
        .map_or(1, std::num::NonZeroUsize::get)
        .min(paths.len().max(1));
    let chunk = paths.len().div_ceil(workers).max(1);
    std::thread::scope(|s| {
        let parts: Vec<_> = paths
            .chunks(chunk)
            .map(|part| {
                s.spawn(move || {
                    part.iter()
                        .map(|p| read(p).map_err(|e| e.to_string()))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        parts
            .into_iter()
            .flat_map(|h| {
                h.join()
                    .unwrap_or_else(|_| vec![Err("could not be read".to_string()); chunk])
            })
            .take(paths.len())
            .collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn files_come_back_in_order_with_the_unreadable_ones_named() {
        let dir = tempfile::tempdir().unwrap();
        let mut paths = Vec::new();
        for i in 0..7 {
            let p = dir.path().join(format!("s{i}.toml"));
            let (mut store, _) = super::super::Store::open(&p).unwrap();
            store.set_student(&format!("s{i}"));
            store.save().unwrap();
            paths.push(p);
        }
        let bad = dir.path().join("bad.toml");
        std::fs::write(&bad, "attempts = \"three\"").unwrap();
        paths.insert(3, bad);
        let read = read_many(&paths);
        assert_eq!(read.len(), 8);
        assert!(read[3].is_err());
        let ids: Vec<_> = read
            .iter()
            .filter_map(|r| r.as_ref().ok())
            .map(|p| p.student.clone().unwrap())
            .collect();
        assert_eq!(ids, ["s0", "s1", "s2", "s3", "s4", "s5", "s6"]);
    }
}
