//! The build id: a checksum of the Python files of `python/entrobot` this extension is built
//! with, embedded in the extension (`ENTROBOT_BUILD_ID`, exported as
//! `entrobot._entrobot.BUILD_ID`). The package recomputes it from its own files at import and
//! refuses an extension built beside other Python files (a stale build shadowing a fresh one).
//! File contents are hashed, never file times: they mean nothing once the files are in a wheel.
//!
//! The checksum (the package's `_build_id` function computes the same): for every `.py` file
//! under the package, sorted by its `/`-separated path relative to the package, the path, a NUL
//! byte, the contents and a NUL byte, fed to CRC-32 (IEEE, as zlib) and to Adler-32; the id
//! is `VERSION+CRC32ADLER32` in hex.

use std::fs;
use std::path::{Path, PathBuf};

fn main() {
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let package = manifest.join("../../python/entrobot");
    println!("cargo:rerun-if-changed={}", package.display());
    let mut files = Vec::new();
    collect(&package, &package, &mut files);
    files.sort();
    let mut bytes = Vec::new();
    for (rel, path) in &files {
        bytes.extend_from_slice(rel.as_bytes());
        bytes.push(0);
        bytes.extend_from_slice(&fs::read(path).expect("a readable Python file"));
        bytes.push(0);
    }
    println!(
        "cargo:rustc-env=ENTROBOT_BUILD_ID={}+{:08x}{:08x}",
        std::env::var("CARGO_PKG_VERSION").expect("set by cargo"),
        crc32(&bytes),
        adler32(&bytes)
    );
}

/// Every `.py` file under `dir` with its path relative to `root`.
fn collect(root: &Path, dir: &Path, out: &mut Vec<(String, PathBuf)>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            if path.file_name().is_some_and(|n| n != "__pycache__") {
                collect(root, &path, out);
            }
        } else if path.extension().is_some_and(|e| e == "py") {
            let rel = path.strip_prefix(root).expect("under the package");
            let rel: Vec<String> = rel
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            out.push((rel.join("/"), path));
        }
    }
}

/// CRC-32 (IEEE 802.3, reflected, as zlib's `crc32`).
fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 != 0 {
                (crc >> 1) ^ 0xedb8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

/// Adler-32 (as zlib's `adler32`).
fn adler32(bytes: &[u8]) -> u32 {
    let (mut a, mut b) = (1u32, 0u32);
    for &x in bytes {
        a = (a + u32::from(x)) % 65_521;
        b = (b + a) % 65_521;
    }
    (b << 16) | a
}
