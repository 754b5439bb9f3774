//! A synthetic race written through the race file's own writer, in which only one
//! parameter decides the outcome, and a real (tiny) tune read back.

use super::figures::{
    elites_svg, experiments_svg, importance_svg, parallel_svg, race_json, sampling_svg,
};
use super::*;
use crate::colony::registry::{Domain, Value};
use crate::colony::uniform;
use crate::experiment::tune::file::RaceFile;
use rand::SeedableRng;
use serde_json::json;

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("antlab-race-analysis-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    let _ = std::fs::remove_file(&p);
    p
}

fn outcome(seed: u64, length: Option<f64>) -> RunOutcome {
    RunOutcome {
        seed,
        found: length.is_some(),
        length,
        turns: length.map(|_| 4),
        convergence: length.map(|_| 9),
        seconds: 0.01,
        moves: 1000,
        curve: None,
    }
}

/// 60 candidates over six parameters, two maps, three rounds each; a run's length grows
/// with |beta − 12| only (and fails when beta < 3): the rest is noise-free decoration.
fn synthetic(path: &std::path::Path, finish: bool) {
    let names = [
        "alpha",
        "beta",
        "rho",
        "a",
        "dead_end",
        "adaptive_heuristic",
    ];
    let inputs = json!({
        "maps": [{"name": "maps/one.txt"}, {"name": "maps/two.txt"}],
        "params": names,
        "seed": 1,
        "first_test": 5,
    });
    let mut f = RaceFile::create(path, &inputs, false).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let mut entrants = Vec::new();
    for id in 0..60 {
        let mut c = Config::default();
        for n in names {
            let p = registry::find(n).unwrap();
            let v = match p.domain().unwrap() {
                Domain::Numeric { lo, hi, .. } => Value::Float(lo + (hi - lo) * uniform(&mut rng)),
                Domain::Categorical(v) => v[(uniform(&mut rng) * v.len() as f64) as usize],
            };
            p.put(&mut c, v).unwrap();
        }
        f.candidate(id, &c).unwrap();
        entrants.push(id);
        let beta = c.params.beta;
        let mut runs = Vec::new();
        for round in 0..3 {
            for map in 0..2 {
                let base = [28.0, 40.0][map];
                let length = (beta >= 3.0).then(|| base * (1.0 + (beta - 12.0).abs() / 20.0));
                runs.push((id, round, map, outcome(1 + round as u64, length)));
            }
        }
        let refs: Vec<(usize, usize, usize, &RunOutcome)> =
            runs.iter().map(|(c, r, m, o)| (*c, *r, *m, o)).collect();
        f.runs(&refs).unwrap();
    }
    if finish {
        f.race_end(&RaceEnd {
            race: 1,
            post_selection: false,
            entrants: entrants.clone(),
            survivors: vec![5, 9, 2],
            elites: vec![5, 9],
        })
        .unwrap();
        f.finish().unwrap();
    }
}

#[test]
fn a_synthetic_race_decided_by_one_parameter_ranks_it_first() {
    let path = scratch("one.jsonl");
    synthetic(&path, true);
    let a = load(&path).unwrap();
    assert!(a.finished);
    assert_eq!(a.candidates.len(), 60);
    assert_eq!(a.runs, 360);
    assert_eq!(a.importance[0].param.name, "beta", "{:?}", a.importance);
    assert!(a.importance[0].share > 0.5, "{:?}", a.importance[0]);
    assert_eq!(a.top.iter().filter(|&&t| t).count(), 6, "a tenth of 60");
    // The top candidates are the ones whose beta is nearest 12.
    let mut by_beta: Vec<&Raced> = a.candidates.iter().collect();
    by_beta.sort_by(|x, y| {
        (x.config.params.beta - 12.0)
            .abs()
            .total_cmp(&(y.config.params.beta - 12.0).abs())
    });
    let nearest: Vec<usize> = by_beta.iter().take(6).map(|c| c.id).collect();
    let mut top = a.top_ids();
    top.sort_unstable();
    let mut nearest_sorted = nearest.clone();
    nearest_sorted.sort_unstable();
    assert_eq!(top, nearest_sorted);
    // `a` acts only where adaptive_heuristic is on.
    let on = a
        .candidates
        .iter()
        .filter(|c| c.config.strategies.adaptive_heuristic)
        .count();
    let imp_a = a.importance.iter().find(|i| i.param.name == "a").unwrap();
    assert_eq!(imp_a.active, on);
    assert!(on < 60);
    assert_eq!(
        a.final_elites(),
        (
            vec![5, 9],
            Some(5),
            "the elites of the last race that ended"
        )
    );
    assert_eq!(a.best_known[0].map(|b| b >= 28.0), Some(true));
    let v = race_json(&a);
    assert_eq!(v["importance"][0]["param"], "beta");
    assert_eq!(v["races"][0]["elites"], json!([5, 9]));
    for svg in [
        importance_svg(&a),
        parallel_svg(&a),
        sampling_svg(&a),
        experiments_svg(&a),
        elites_svg(&a),
    ] {
        roxmltree::Document::parse(&svg).unwrap();
    }
}

#[test]
fn an_interrupted_race_is_read_as_far_as_it_went() {
    let path = scratch("cut.jsonl");
    synthetic(&path, false);
    // A crash in the middle of a line.
    let mut text = std::fs::read_to_string(&path).unwrap();
    text += "{\"run\":[3,9,0],\"outc";
    std::fs::write(&path, &text).unwrap();
    let before = std::fs::read(&path).unwrap();
    let a = load(&path).unwrap();
    assert_eq!(
        std::fs::read(&path).unwrap(),
        before,
        "reading changes nothing"
    );
    assert!(!a.finished);
    assert!(a.races.is_empty());
    assert_eq!(
        a.race_numbers(),
        [1],
        "every candidate is in the race under way"
    );
    let (elites, winner, how) = a.final_elites();
    assert_eq!(elites.len(), 5);
    assert_eq!(winner, None);
    assert!(how.starts_with("no race ended"));
    assert_eq!(a.importance[0].param.name, "beta");
}

#[test]
fn a_tiny_tune_reads_back_with_its_races_and_its_winner() {
    use crate::experiment::tune::{Bench, Space, TuneSpec, inputs, tune};
    let instances = [crate::experiment::testing::paper20()];
    let mut base = crate::experiment::testing::small("msaaco");
    base.params.ants = 6;
    base.params.iterations = 6;
    let spec = TuneSpec::new(vec!["beta".into(), "dead_end".into(), "rho".into()], 150, 2);
    let space = Space::new(&spec.params, &base).unwrap();
    let path = scratch("tune.jsonl");
    let file = RaceFile::create(&path, &inputs(&instances, &space, &spec), false).unwrap();
    let mut bench = Bench::new(&instances, spec.seed, crate::experiment::Control::none());
    bench.record(file, Default::default());
    let t = tune(&mut bench, &space, &spec).unwrap();
    drop(bench);
    let a = load(&path).unwrap();
    assert!(a.finished);
    assert_eq!(
        a.races.iter().filter(|r| !r.post_selection).count(),
        t.races.len()
    );
    for (end, record) in a.races.iter().zip(&t.races) {
        assert_eq!(end.entrants, record.entrants);
        assert_eq!(end.survivors, record.survivors);
    }
    let (elites, winner, _) = a.final_elites();
    assert_eq!(winner, Some(t.winner));
    assert_eq!(
        elites,
        t.post
            .as_ref()
            .map_or(t.elites.clone(), |p| p.entrants.clone())
    );
    for c in &t.candidates {
        if c.rounds() > 0 {
            assert_eq!(a.candidate(c.id).map(|r| r.race), Some(c.born), "#{}", c.id);
        }
    }
    assert_eq!(a.runs, t.runs_used);
}

#[test]
fn a_stopped_and_resumed_tune_records_each_race_end_once() {
    use crate::experiment::tune::{Bench, Space, TuneError, TuneSpec, inputs, tune};
    let instances = [crate::experiment::testing::paper20()];
    let mut base = crate::experiment::testing::small("msaaco");
    base.params.ants = 6;
    base.params.iterations = 6;
    let spec = TuneSpec::new(vec!["beta".into(), "rho".into()], 150, 4);
    let space = Space::new(&spec.params, &base).unwrap();
    let path = scratch("resumed.jsonl");
    let inputs = inputs(&instances, &space, &spec);
    let control = crate::experiment::Control::none();
    let mut bench = Bench::new(&instances, spec.seed, control);
    bench.record(
        RaceFile::create(&path, &inputs, false).unwrap(),
        Default::default(),
    );
    bench.stop_after = Some(90);
    assert!(matches!(
        tune(&mut bench, &space, &spec),
        Err(TuneError::Stopped { .. })
    ));
    drop(bench);
    let held = load(&path).unwrap().races.len();
    assert!(held >= 1, "a race ended before the stop");
    let resume = || {
        let (file, journal) = RaceFile::resume(&path, &inputs, &instances).unwrap();
        let mut bench = Bench::new(&instances, spec.seed, control);
        bench.record(file, journal);
        tune(&mut bench, &space, &spec).unwrap()
    };
    let t = resume();
    let a = load(&path).unwrap();
    assert!(a.finished);
    assert_eq!(a.races.len(), t.races.len() + usize::from(t.post.is_some()));
    let numbers: Vec<usize> = a.races.iter().map(|r| r.race).collect();
    assert_eq!(numbers, (1..=a.races.len()).collect::<Vec<_>>());
    // Resuming the finished race (to print its report again) writes nothing.
    let before = std::fs::read(&path).unwrap();
    resume();
    assert_eq!(std::fs::read(&path).unwrap(), before);
}
