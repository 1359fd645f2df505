//! Embeds every `lessons/*.toml` into the binary, so `gimbal` runs from any directory.
//! A new lesson file needs no Rust code: it is picked up here.

use std::fmt::Write as _;
use std::path::Path;

fn main() {
    println!("cargo:rerun-if-changed=lessons");
    // Read when the script runs, not when it was compiled: cargo may reuse a compiled
    // build script for a checkout in another directory (a shared target directory).
    let manifest = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let dir = Path::new(&manifest).join("lessons");
    let entries = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot read the lessons in {}: {e}", dir.display()));
    let mut names: Vec<String> = entries
        .filter_map(Result::ok)
        .filter_map(|e| e.file_name().into_string().ok())
        .filter(|n| n.ends_with(".toml"))
        .collect();
    assert!(
        !names.is_empty(),
        "no lessons/*.toml in {}: the tutor would ship without lessons",
        dir.display()
    );
    names.sort();
    let mut code = String::from("pub static LESSONS: &[(&str, &str)] = &[\n");
    for n in &names {
        let path = dir.join(n);
        println!("cargo:rerun-if-changed={}", path.display());
        let _ = writeln!(
            code,
            "    ({n:?}, include_str!({:?})),",
            path.display().to_string()
        );
    }
    code.push_str("];\n");
    let out = Path::new(&std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"))
        .join("embedded_lessons.rs");
    std::fs::write(out, code).expect("OUT_DIR is writable");
}
