//! The integration tests, one test target: each file beside this one is a module of it, so
//! `cargo test` compiles and links the crate into one test binary instead of one per file
//! (Cargo.toml sets `autotests = false` and names this file as the only `[[test]]`).
//!
//! A new file here must be added as a `mod` below; `every_test_file_is_a_module` fails
//! until it is. Run one module with `cargo test --release --test it MODULE::`.

mod common;

mod bad_input;
mod cli_path;
mod cli_records;
mod colony_invariants;
mod completions_cli;
mod docs;
mod experiment_cli;
mod figure_snapshots;
mod gap_split_cli;
mod guided_optimum;
mod import_cycles;
mod input_files;
mod landscape_cli;
mod long_commands;
mod maps_found;
mod movingai;
mod paper_claims;
mod parsers_fuzz;
mod race_cli;
mod race_file_props;
mod registry_panel;
mod render_cli;
mod report_cli;
mod search_props;
mod shared_data;
mod snap_cli;
mod themes;
mod tui_ab;
mod tui_e2e;
mod tui_files;
mod tui_guided;
mod tui_input;
mod tui_inspector;
mod tui_landscape;
mod tui_live_edits;
mod tui_palette;
mod tui_panels;
mod tui_params;
mod tui_pickers;
mod tui_presets;
mod tui_pty;
mod tui_snapshots;
mod tui_structure;
mod tui_time_travel;
mod tui_usability;
mod tui_verdict;
mod tune_cli;
mod tuning_log;
mod watch;

mod layout {
    //! The one-target layout holds: no test file is left out of it, and no snapshot is named
    //! for a module that is not here (a snapshot written before the files were gathered, or
    //! one orphaned by a rename, would otherwise lie unread).

    use std::collections::BTreeSet;
    use std::path::Path;

    fn tests_dir() -> &'static Path {
        Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests"))
    }

    /// The modules this file declares (`mod NAME;` lines).
    fn declared() -> BTreeSet<String> {
        let root = std::fs::read_to_string(tests_dir().join("it.rs")).expect("tests/it.rs");
        root.lines()
            .filter_map(|l| l.strip_prefix("mod ")?.strip_suffix(';'))
            .map(str::to_owned)
            .collect()
    }

    /// Names in `dir` ending in `ext`, without it.
    fn stems(dir: &Path, ext: &str) -> BTreeSet<String> {
        std::fs::read_dir(dir)
            .expect("a readable folder")
            .map(|e| {
                e.expect("a folder entry")
                    .file_name()
                    .to_string_lossy()
                    .into_owned()
            })
            .filter_map(|n| n.strip_suffix(ext).map(str::to_owned))
            .collect()
    }

    #[test]
    fn every_test_file_is_a_module() {
        let mut files = stems(tests_dir(), ".rs");
        files.remove("it");
        let declared = declared();
        let missing: Vec<_> = files.difference(&declared).collect();
        assert!(
            missing.is_empty(),
            "tests/{{{}}}.rs are not compiled: add `mod NAME;` to tests/it.rs",
            missing
                .iter()
                .map(|s| s.as_str())
                .collect::<Vec<_>>()
                .join(",")
        );
    }

    #[test]
    fn every_snapshot_belongs_to_a_module() {
        let declared = declared();
        let stray: Vec<String> = stems(&tests_dir().join("snapshots"), ".snap")
            .into_iter()
            .filter(|name| {
                let module = name
                    .strip_prefix("it__")
                    .and_then(|rest| rest.split("__").next());
                !module.is_some_and(|m| declared.contains(m))
            })
            .collect();
        assert!(
            stray.is_empty(),
            "tests/snapshots/ holds snapshots no module of tests/it.rs writes \
             (insta names them it__MODULE__NAME.snap): {stray:?}"
        );
    }
}
