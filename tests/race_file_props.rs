//! A race file with any one record changed — a byte, a number, a line removed, doubled or
//! moved, the file cut where a crash would cut it — is refused, or resumes to the winner of
//! the race that wrote it. (Changes made by hand or by a fault; a forger who recomputes the
//! hash chain is met by the checks of what a run can be, not by this property.)
//!
//! 200 cases by default; `PROPTEST_CASES=N` runs N, at most 5,000: a refused case costs a
//! read of the file, but a resumed one replays the race (about 0.2 s), so the long run of
//! the parsers' properties (a million cases) would take days here.

use antlab::colony::Config;
use antlab::experiment::Control;
use antlab::experiment::tune::file::{Journal, RaceFile};
use antlab::experiment::tune::{self, Bench, Space, TuneSpec};
use antlab::grid::Problem;
use proptest::prelude::*;
use serde_json::Value;
use std::path::Path;
use std::sync::OnceLock;

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(200)
        .min(5000)
}

/// The race every case starts from: its inputs, the file's text and the winner.
struct Race {
    instances: Vec<Problem>,
    space: Space,
    spec: TuneSpec,
    inputs: Value,
    text: String,
    winner: Config,
}

fn base() -> Config {
    let mut c = antlab::preset::builtin::builtin("msaaco").unwrap().config();
    c.params.ants = 4;
    c.params.iterations = 4;
    c
}

/// Runs the tune on `path`'s race file (created, or resumed with `journal`).
fn run(race: &Race, file: RaceFile, journal: Journal) -> Result<Config, String> {
    let mut bench = Bench::new(&race.instances, race.spec.seed, Control::none());
    bench.record(file, journal);
    let tuned = tune::tune(&mut bench, &race.space, &race.spec).map_err(|e| e.to_string())?;
    Ok(tuned.winner().config.clone())
}

fn race() -> &'static Race {
    static RACE: OnceLock<Race> = OnceLock::new();
    RACE.get_or_init(|| {
        let instances = vec![Problem::bundled()];
        let space = Space::new(&[], &base()).unwrap();
        let spec = TuneSpec::new(Vec::new(), 400, 3);
        let inputs = tune::inputs(&instances, &space, &spec);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("race.jsonl");
        let mut race = Race {
            instances,
            space,
            spec,
            inputs,
            text: String::new(),
            winner: Config::default(),
        };
        let file = RaceFile::create(&path, &race.inputs, false).unwrap();
        race.winner = run(&race, file, Journal::default()).unwrap();
        race.text = std::fs::read_to_string(&path).unwrap();
        race
    })
}

/// One change to the file's text.
#[derive(Clone, Debug)]
enum Change {
    /// The byte at (line, position) replaced by another printable one.
    Byte(usize, usize, u8),
    /// The n-th number of a line replaced by another.
    Number(usize, usize, f64),
    Remove(usize),
    Double(usize),
    Swap(usize, usize),
    /// The file cut after this many bytes (a crash while writing).
    Cut(usize),
}

fn change() -> impl Strategy<Value = Change> {
    prop_oneof![
        (any::<usize>(), any::<usize>(), 32u8..127).prop_map(|(l, p, b)| Change::Byte(l, p, b)),
        (any::<usize>(), any::<usize>(), -1e3f64..1e3)
            .prop_map(|(l, n, x)| Change::Number(l, n, x)),
        any::<usize>().prop_map(Change::Remove),
        any::<usize>().prop_map(Change::Double),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Change::Swap(a, b)),
        any::<usize>().prop_map(Change::Cut),
    ]
}

/// The text with `change` made; `None` when it changes nothing.
fn changed(text: &str, change: &Change) -> Option<String> {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let n = lines.len();
    match *change {
        Change::Byte(l, p, b) => {
            let line = &mut lines[l % n];
            let at = p % line.len();
            if line.as_bytes()[at] == b
                || !line.is_char_boundary(at)
                || !line.is_char_boundary(at + 1)
            {
                return None;
            }
            line.replace_range(at..at + 1, &(b as char).to_string());
        }
        Change::Number(l, k, x) => {
            let line = &mut lines[l % n];
            let numbers: Vec<(usize, usize)> = number_spans(line);
            if numbers.is_empty() {
                return None;
            }
            let (from, to) = numbers[k % numbers.len()];
            let new = format!("{x}");
            if line[from..to] == new {
                return None;
            }
            line.replace_range(from..to, &new);
        }
        Change::Remove(l) => {
            lines.remove(l % n);
        }
        Change::Double(l) => {
            let copy = lines[l % n].clone();
            lines.insert(l % n, copy);
        }
        Change::Swap(a, b) => {
            let (a, b) = (a % n, b % n);
            if lines[a] == lines[b] {
                return None;
            }
            lines.swap(a, b);
        }
        Change::Cut(at) => {
            let mut at = at % text.len();
            while !text.is_char_boundary(at) {
                at -= 1;
            }
            return Some(text[..at].to_string());
        }
    }
    Some(lines.join("\n") + "\n")
}

/// Byte spans of the JSON numbers in `line`.
fn number_spans(line: &str) -> Vec<(usize, usize)> {
    let b = line.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let mut in_string = false;
    while i < b.len() {
        let c = b[i];
        if c == b'"' {
            in_string = !in_string;
        } else if !in_string && (c == b'-' || c.is_ascii_digit()) {
            let start = i;
            while i < b.len() && (b[i].is_ascii_digit() || b"-+.eE".contains(&b[i])) {
                i += 1;
            }
            out.push((start, i));
            continue;
        }
        i += 1;
    }
    out
}

fn resumed(race: &Race, path: &Path) -> Result<Config, String> {
    let (file, journal) =
        RaceFile::resume(path, &race.inputs, &race.instances).map_err(|e| e.to_string())?;
    run(race, file, journal)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn a_race_file_with_one_record_changed_is_refused_or_resumes_to_the_same_winner(
        change in change()
    ) {
        let race = race();
        let Some(text) = changed(&race.text, &change) else {
            return Ok(());
        };
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("race.jsonl");
        std::fs::write(&path, &text).unwrap();
        match resumed(race, &path) {
            Err(e) => prop_assert!(e.contains("race.jsonl"), "a refusal names the file: {}", e),
            Ok(winner) => prop_assert_eq!(winner, race.winner.clone(), "{:?}", change),
        }
    }
}

#[test]
fn the_unchanged_file_resumes_to_its_winner_and_the_race_is_large_enough() {
    let race = race();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("race.jsonl");
    std::fs::write(&path, &race.text).unwrap();
    assert_eq!(resumed(race, &path).unwrap(), race.winner);
    let runs = race
        .text
        .lines()
        .filter(|l| l.starts_with("{\"run\""))
        .count();
    assert!(runs >= 40, "{runs} run records");
}
