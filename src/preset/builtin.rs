//! The presets shipped in `presets/`, compiled in so that `antlab` works from any directory:
//! `--preset msaaco` names a built-in preset, `--preset my.ron` a file.

use super::Preset;
use crate::fsio::SourceError;
use std::path::{Path, PathBuf};

/// (name, RON text) of every shipped preset.
pub const BUILTIN: &[(&str, &str)] = &[
    ("aco", include_str!("../../presets/aco.ron")),
    ("aco1", include_str!("../../presets/aco1.ron")),
    ("aco2", include_str!("../../presets/aco2.ron")),
    ("aco3", include_str!("../../presets/aco3.ron")),
    ("msaaco", include_str!("../../presets/msaaco.ron")),
    ("table3", include_str!("../../presets/table3.ron")),
    ("table5", include_str!("../../presets/table5.ron")),
    ("section4-5", include_str!("../../presets/section4-5.ron")),
    // Tuned by antlab, not the paper's (see the file's comment).
    (
        "msaaco-robust",
        include_str!("../../presets/msaaco-robust.ron"),
    ),
];

/// The shipped preset called `name`.
pub fn builtin(name: &str) -> Option<Preset> {
    BUILTIN.iter().find(|(n, _)| *n == name).map(|(n, text)| {
        Preset::parse(text, &format!("presets/{n}.ron"))
            .expect("shipped presets are valid (tested)")
    })
}

/// A `--preset` argument: an existing file, else the name of a shipped preset. Returns the
/// preset and, for a file, its path (so it can be watched).
pub fn resolve(arg: &str) -> Result<(Preset, Option<PathBuf>), SourceError> {
    let path = Path::new(arg);
    if path.exists() {
        return Ok((Preset::load(path)?, Some(path.to_path_buf())));
    }
    if let Some(p) = builtin(arg.trim_end_matches(".ron")) {
        return Ok((p, None));
    }
    let names: Vec<&str> = BUILTIN.iter().map(|(n, _)| *n).collect();
    Err(SourceError::File {
        file: arg.to_string(),
        message: format!(
            "no such file, and no shipped preset of that name (shipped: {})",
            names.join(", ")
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::{Config, Variant};

    #[test]
    fn every_shipped_preset_loads_and_variants_match_table1() {
        for (name, text) in BUILTIN {
            let p = Preset::parse(text, name).unwrap();
            assert_eq!(&p.name, name);
        }
        for v in Variant::ALL {
            assert_eq!(
                builtin(v.name()).unwrap().config(),
                Config::variant(v),
                "{v:?}"
            );
        }
        let t5 = builtin("table5").unwrap();
        assert_eq!(
            (
                t5.params.ants,
                t5.params.iterations,
                t5.params.alpha,
                t5.params.q
            ),
            (60, 200, 1.1, 100.0)
        );
        let s45 = builtin("section4-5").unwrap();
        assert_eq!(
            (s45.params.alpha, s45.params.beta, s45.params.q),
            (1.1, 6.0, 100.0)
        );
        assert_eq!(builtin("table3").unwrap().params.q, 2.5);
    }

    #[test]
    fn files_on_disk_match_the_compiled_copies() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets");
        let mut on_disk = 0;
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "ron") {
                on_disk += 1;
                let name = path.file_stem().unwrap().to_str().unwrap().to_string();
                let p = Preset::load(&path).unwrap();
                assert_eq!(Some(p), builtin(&name), "{name}");
            }
        }
        assert_eq!(on_disk, BUILTIN.len());
    }

    #[test]
    fn resolve_names_and_files() {
        assert_eq!(resolve("aco2").unwrap().0.name, "aco2");
        assert!(resolve("nonexistent-preset").is_err());
    }
}
