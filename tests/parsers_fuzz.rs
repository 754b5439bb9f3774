//! Arbitrary input to every parser (native, MovingAI map and scen, 0/1 matrix, RON preset,
//! the workbench's keys.ron and key names, tuning logs, snapshot suites, merge parts, race
//! files): never a panic, and whatever parses writes back and re-parses equal.
//!
//! 3,000 cases per test by default; `PROPTEST_CASES=N` runs N per test (the long run in
//! the README: `PROPTEST_CASES=1000000 cargo test --release --test it parsers_fuzz::`,
//! the module's tests alone in the one test target).

use antlab::fsio::decode_utf8;
use antlab::grid::{Map, MapFormat, parse_scen, write_scen};
use antlab::preset::Preset;
use antlab::tui::keymap::{Key, Keymap, config as keys};
use proptest::prelude::*;
use std::sync::OnceLock;

/// `sample` with up to three edits: a cut, or a few syntax characters put in, at random
/// places — nearly valid input, which reaches deeper into a parser than noise.
fn mutated(sample: &'static str) -> impl Strategy<Value = String> {
    let edit = (
        any::<usize>(),
        any::<bool>(),
        "[(){}\\[\\]:,\"0-9a-z.\\- \n]{0,4}",
    );
    prop::collection::vec(edit, 0..4).prop_map(move |edits| {
        let mut text = sample.to_string();
        for (at, cut, insert) in edits {
            let mut at = at % (text.len() + 1);
            while !text.is_char_boundary(at) {
                at -= 1;
            }
            if cut {
                text.truncate(at);
            } else {
                text.insert_str(at, &insert);
            }
        }
        text
    })
}

/// A new file holding `text`, for the properties whose parser reads a file; removed when
/// dropped. In memory (`/dev/shm`) where there is one, and a new name every case: on a disk,
/// making and removing a file costs a thousand times the parse (a file truncated and
/// rewritten is even written through at once by ext4).
struct Scratch(std::path::PathBuf);

impl Scratch {
    fn new(name: &str, text: &str) -> Scratch {
        static DIR: OnceLock<tempfile::TempDir> = OnceLock::new();
        static N: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let dir = DIR
            .get_or_init(|| {
                let shm = std::path::Path::new("/dev/shm");
                match shm.is_dir() {
                    true => tempfile::tempdir_in(shm),
                    false => tempfile::tempdir(),
                }
                .unwrap()
            })
            .path();
        let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let path = dir.join(format!("{n}-{name}"));
        std::fs::write(&path, text).unwrap();
        Scratch(path)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

fn bundled() -> &'static [antlab::grid::Problem] {
    static P: OnceLock<Vec<antlab::grid::Problem>> = OnceLock::new();
    P.get_or_init(|| vec![antlab::grid::Problem::bundled()])
}

/// A valid tuning log (the bundled map, one change), as the workbench writes it.
fn log_sample() -> &'static str {
    static S: OnceLock<String> = OnceLock::new();
    S.get_or_init(|| {
        use antlab::tuning_log::*;
        let problem = antlab::grid::Problem::bundled();
        let text = problem.map.to_text();
        let at = |iteration, moves| Position { iteration, moves };
        let spec = antlab::colony::registry::lookup("rho").unwrap();
        let change = ParamChange::new(
            spec,
            antlab::colony::registry::Value::Float(0.2),
            antlab::colony::registry::Value::Float(0.3),
        );
        TuningLog {
            version: VERSION,
            map: MapRecord {
                name: "paper20".into(),
                path: None,
                absolute: None,
                hash: antlab::grid::content_hash(text.as_bytes()),
                text: Some(text),
                start: problem.start,
                target: problem.target,
                scenario: None,
            },
            seed: 1,
            preset: PresetLabel {
                name: "msaaco".into(),
                file: None,
            },
            config: antlab::colony::Config::default(),
            changes: vec![Entry {
                at: at(2, 120),
                change: Change::Set {
                    what: "rho".into(),
                    params: vec![change],
                },
            }],
            end: End {
                at: at(5, 700),
                preset: PresetLabel {
                    name: "msaaco".into(),
                    file: None,
                },
            },
        }
        .to_ron()
    })
}

const SUITE_SAMPLE: &str = "(cases: [\n  (name: \"a\", preset: \"msaaco\", seed: 1, iterations: 2,\n   overlays: [\"best\"], set: [\"a=2\"], size: (80, 24)),\n])\n";

/// A valid shard part of `trials` (two runs).
fn part_sample() -> &'static str {
    static S: OnceLock<String> = OnceLock::new();
    S.get_or_init(|| {
        use antlab::experiment::shard::{Campaign, Shard};
        use antlab::experiment::{Arm, Control, Keep};
        let p = antlab::grid::Problem::bundled();
        let mut c = antlab::colony::Config::default();
        c.params.ants = 3;
        c.params.iterations = 3;
        let mut campaign = Campaign::shard(Shard { index: 1, count: 2 }, Control::none());
        campaign
            .run(&[Arm::new(&p, c, 1, 4)], Keep::default())
            .unwrap();
        serde_json::to_string(&campaign.part("trials", vec!["trials".into()]).unwrap()).unwrap()
    })
}

/// A valid race file: header, a candidate, two runs.
fn race_sample() -> &'static str {
    static S: OnceLock<String> = OnceLock::new();
    S.get_or_init(|| {
        use antlab::experiment::tune::file::RaceFile;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("race.jsonl");
        let mut f = RaceFile::create(&path, &serde_json::json!({"seed": 1}), false).unwrap();
        f.candidate(0, &antlab::colony::Config::default()).unwrap();
        let o = antlab::experiment::RunOutcome {
            seed: 1,
            found: true,
            length: Some(34.0),
            turns: Some(5),
            convergence: Some(3),
            seconds: 0.01,
            moves: 300,
            curve: None,
        };
        f.runs(&[(0, 0, 0, &o)]).unwrap();
        drop(f);
        std::fs::read_to_string(&path).unwrap()
    })
}

/// Cases per test: `PROPTEST_CASES` when set, else 3,000.
fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3000)
}

fn keymap() -> &'static Keymap {
    static K: OnceLock<Keymap> = OnceLock::new();
    K.get_or_init(Keymap::defaults)
}

/// keys.ron-like text: maps of binding names (real and not) to key spellings (good and
/// broken), with comments, odd spacing and cuts.
fn keys_like() -> impl Strategy<Value = String> {
    let name = prop::sample::select(vec![
        "normal.run",
        "edit.toggle_obstacle",
        "global.redraw",
        "prompt.apply",
        "normal.rn",
        "run",
        "list.close",
        "question.yes",
        "",
        "screen.quit",
        "help.close",
    ]);
    let key = prop::sample::select(vec![
        "x",
        "ctrl-x",
        "space",
        "n",
        "f13",
        "ctrl-",
        "shift-n",
        "alt-ctrl-d",
        "é",
        "",
        "up",
        "pgdn",
        "ctrl-c",
        "l",
        "?",
        "-",
    ]);
    let value = prop_oneof![
        key.clone().prop_map(|k| format!("{k:?}")),
        prop::collection::vec(key, 0..3).prop_map(|v| format!("{v:?}")),
        Just("3".to_string()),
    ];
    let entry = (name, value).prop_map(|(n, v)| format!("{n:?}: {v}"));
    (
        prop::collection::vec(entry, 0..5),
        prop::sample::select(vec!["", "// mine\n", "\n\n"]),
        0usize..200,
    )
        .prop_map(|(entries, head, cut)| {
            let text = format!("{head}{{{}}}", entries.join(",\n "));
            text.chars().take(cut.max(1)).collect()
        })
}

/// Lines built from the characters the map formats care about, with every kind of line
/// ending, so that many inputs parse and the odd ones sit where parsers look.
fn map_like() -> impl Strategy<Value = String> {
    let cell = prop::sample::select(vec![
        ".", ".", ".", "#", "S", "T", " ", "0", "1", "0", ",", "@", "G", "x", "\t", "\r", "é",
    ]);
    let line = (
        prop::sample::select(vec!["", "", "", ";", "%", " "]),
        prop::collection::vec(cell, 0..12),
        prop::sample::select(vec!["\n", "\n", "\r\n", "\r\r\n", ""]),
    )
        .prop_map(|(head, cells, end)| format!("{head}{}{end}", cells.concat()));
    prop::collection::vec(line, 0..10).prop_map(|v| v.concat())
}

/// Nearly valid native maps: rows of one width, comments between them, odd line endings.
fn native_like() -> impl Strategy<Value = String> {
    let end = || prop::sample::select(vec!["\n", "\r\n", "\r\r\n", "\n\n"]);
    (1usize..6).prop_flat_map(move |w| {
        let row = (
            prop::collection::vec(prop::sample::select(vec!['.', '.', '#', 'S', 'T']), w),
            end(),
        )
            .prop_map(|(cells, e)| format!("{}{e}", cells.into_iter().collect::<String>()));
        let comment = ("[ a-z\r:é]{0,8}", end()).prop_map(|(c, e)| format!(";{c}{e}"));
        prop::collection::vec(prop_oneof![3 => row, 1 => comment], 1..8).prop_map(|v| v.concat())
    })
}

fn movingai_like() -> impl Strategy<Value = String> {
    (0usize..5, 0usize..5, map_like(), any::<bool>()).prop_map(|(h, w, body, crlf)| {
        let nl = if crlf { "\r\n" } else { "\n" };
        format!("type octile{nl}height {h}{nl}width {w}{nl}map{nl}{body}")
    })
}

fn scen_like() -> impl Strategy<Value = String> {
    prop::collection::vec(
        (
            0u32..9,
            "[a-z/]{0,6}(\\.map)?",
            0usize..6,
            0usize..6,
            0usize..7,
            0usize..7,
            0usize..7,
            0usize..7,
            prop::sample::select(vec!["1", "3.41421", "2.00000000", "x", "-1", "1e3", "inf"]),
        ),
        0..5,
    )
    .prop_map(|lines| {
        let mut out = String::from("version 1\n");
        for (b, m, w, h, sx, sy, gx, gy, o) in lines {
            out += &format!("{b}\t{m}\t{w}\t{h}\t{sx}\t{sy}\t{gx}\t{gy}\t{o}\n");
        }
        out
    })
}

fn check_map_round_trip(text: &str, format: MapFormat) {
    if let Ok(m) = Map::parse(text, "fuzz", format) {
        let written = m.to_text();
        let again = Map::parse(&written, "fuzz", format)
            .unwrap_or_else(|e| panic!("written map does not parse: {e}\n{written:?}"));
        assert_eq!(again, m, "round trip changed the map; written: {written:?}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn keys_ron_never_panics_and_overrides_never_collide(text in keys_like()) {
        if let Ok((k, _, _)) = keys::parse(&text, "keys.ron", keymap()) {
            prop_assert!(k.collisions().is_empty(), "{:?}", k.collisions());
        }
    }

    #[test]
    fn key_names_never_panic_and_print_back(s in "[a-zA-Z -]{0,12}|.{0,4}") {
        if let Ok(k) = Key::parse(&s) {
            prop_assert_eq!(Key::parse(&k.to_string()), Ok(k));
        }
    }

    #[test]
    fn native_never_panics_and_round_trips(text in map_like()) {
        check_map_round_trip(&text, MapFormat::Native);
    }

    #[test]
    fn nearly_valid_native_maps_round_trip(text in native_like()) {
        check_map_round_trip(&text, MapFormat::Native);
    }

    #[test]
    fn matrix_never_panics_and_round_trips(text in map_like()) {
        check_map_round_trip(&text, MapFormat::Matrix);
    }

    #[test]
    fn movingai_never_panics_and_round_trips(text in movingai_like()) {
        check_map_round_trip(&text, MapFormat::MovingAi);
    }

    #[test]
    fn scen_never_panics_and_round_trips(text in scen_like()) {
        if let Ok(s) = parse_scen(&text, "fuzz") {
            let again = parse_scen(&write_scen(&s), "fuzz").unwrap();
            prop_assert_eq!(again.len(), s.len());
            for (a, b) in again.iter().zip(&s) {
                prop_assert_eq!((&a.map, a.width, a.height, a.start, a.goal), (&b.map, b.width, b.height, b.start, b.goal));
                prop_assert_eq!(&a.optimal_text, &b.optimal_text);
                prop_assert!(a.optimal == b.optimal);
            }
        }
    }

    #[test]
    fn arbitrary_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..200)) {
        if let Ok(text) = decode_utf8(&bytes, "fuzz", "a map file") {
            for f in [MapFormat::Native, MapFormat::Matrix, MapFormat::MovingAi] {
                check_map_round_trip(&text, f);
            }
            let _ = Map::parse_detect(&text, "fuzz.map");
            let _ = parse_scen(&text, "fuzz");
            let _ = Preset::parse(&text, "fuzz");
            let _ = keys::parse(&text, "fuzz", keymap());
        }
    }

    #[test]
    fn tuning_logs_never_panic_and_round_trip(text in mutated(log_sample())) {
        if let Ok(f) = antlab::tuning_log::TuningLog::parse(&text, "fuzz.log.ron") {
            let again = antlab::tuning_log::TuningLog::parse(&f.log.to_ron(), "fuzz.log.ron");
            prop_assert_eq!(again.map(|g| g.log), Ok(f.log));
        }
    }

    #[test]
    fn snapshot_suites_never_panic(text in mutated(SUITE_SAMPLE)) {
        let file = Scratch::new("suite.ron", &text);
        let path = &file.0;
        if let Err(e) = antlab::snap::load(path) {
            prop_assert!(e.to_string().starts_with(&path.display().to_string()), "{}", e);
        }
    }

    #[test]
    fn merge_parts_never_panic(text in mutated(part_sample())) {
        if let Ok(part) = serde_json::from_str::<antlab::experiment::shard::Part>(&text) {
            let _ = antlab::experiment::shard::combine(vec![("fuzz".into(), part)]);
        }
    }

    #[test]
    fn race_files_never_panic(text in mutated(race_sample())) {
        let file = Scratch::new("race.jsonl", &text);
        let inputs = serde_json::json!({"seed": 1});
        let maps = bundled();
        if let Err(e) = antlab::experiment::tune::file::RaceFile::resume(&file.0, &inputs, maps) {
            prop_assert!(e.to_string().contains("race.jsonl"), "{}", e);
        }
    }

    #[test]
    fn preset_never_panics_and_round_trips(
        a in prop::option::of(-1.0f64..10.0),
        rho in prop::option::of(prop::sample::select(vec![0.0, 0.2, 0.999, 1.0, f64::NAN, -0.1])),
        ants in prop::option::of(0usize..20_000),
        field in prop::sample::select(vec!["", "w_hmin: 0.95,", "beta: 1e400,", "deposit: all,", "bogus: 1,", "diagonal: always,", "q0_schedule: linear,"]),
        cut in 0usize..400,
    ) {
        let mut params = String::new();
        if let Some(a) = a { params += &format!("a: {a:?}, "); }
        if let Some(r) = rho { params += &format!("rho: {r:?}, "); }
        if let Some(n) = ants { params += &format!("ants: {n}, "); }
        if field.starts_with("deposit") || field.starts_with("q0") {
            params = format!("params: ({params}), strategies: ({field})");
        } else {
            params = format!("params: ({params}{field})");
        }
        let text = format!("(name: \"fuzz\", {params})");
        // Every prefix too: truncated files must fail cleanly.
        let truncated = &text[..cut.min(text.len())];
        for t in [text.as_str(), truncated] {
            if let Ok(p) = Preset::parse(t, "fuzz.ron") {
                let again = Preset::parse(&p.to_ron(), "fuzz.ron").unwrap();
                prop_assert_eq!(again, p);
            }
        }
    }
}

#[test]
fn comment_ending_in_carriage_returns_round_trips() {
    check_map_round_trip(";abc\r\r\nS.\n.T\n", MapFormat::Native);
    check_map_round_trip("S.\r\r\n.T\n", MapFormat::Native);
    check_map_round_trip("0 1\r\r\n1 0\n", MapFormat::Matrix);
}
