//! What built this program, recorded in every `manifest.json`: the source version as
//! `git describe --always --dirty` printed it at build time (`unknown` when built outside a
//! git checkout), the rustc version and the target triple. The build script reruns when
//! `.git/HEAD`, the ref it names, `packed-refs` or the index change.

use serde::Serialize;

/// The package version (`Cargo.toml`).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
/// `git describe --always --dirty` at build time, or `unknown`.
pub const GIT_DESCRIBE: &str = env!("ENTROBOT_GIT_DESCRIBE");
/// `rustc --version` of the compiler that built this.
pub const RUSTC: &str = env!("ENTROBOT_RUSTC_VERSION");
/// The target triple built for.
pub const TARGET: &str = env!("ENTROBOT_TARGET");

/// The build's provenance, as the manifests record it (flattened beside `version`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Build {
    /// `git describe --always --dirty` at build time, or `unknown`.
    pub git_describe: &'static str,
    /// The rustc version.
    pub rustc: &'static str,
    /// The target triple.
    pub target: &'static str,
}

/// This build's provenance.
pub const BUILD: Build = Build {
    git_describe: GIT_DESCRIBE,
    rustc: RUSTC,
    target: TARGET,
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_build_is_named() {
        assert!(BUILD.rustc.starts_with("rustc "), "{}", BUILD.rustc);
        assert!(BUILD.target.contains('-'), "{}", BUILD.target);
        assert!(!BUILD.git_describe.is_empty());
        let j = serde_json::to_value(BUILD).unwrap();
        assert_eq!(j["target"], TARGET);
    }
}
