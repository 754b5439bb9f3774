//! The maps collected in `../shared/maps-found/` load, have the size their names say, and
//! A* reproduces the rule (a) top-left → bottom-right lengths of their INDEX.md.

use antlab::grid::{Diagonal, Map, Pos};
use antlab::search::{Algo, plan};
use std::path::PathBuf;

fn dir() -> PathBuf {
    crate::common::shared::public_maps()
}

/// `_20x20` at the end of a file name: (rows, cols).
fn dims(name: &str) -> (usize, usize) {
    let stem = name.trim_end_matches(".txt");
    let size = stem.rsplit('_').next().unwrap_or_default();
    let (r, c) = size
        .split_once('x')
        .unwrap_or_else(|| panic!("no size in {name}"));
    (r.parse().expect("rows"), c.parse().expect("cols"))
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn every_map_loads_with_the_size_in_its_name() {
    let mut count = 0;
    for entry in std::fs::read_dir(dir()).expect("read maps-found") {
        let path = entry.expect("entry").path();
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        if !name.ends_with(".txt") {
            continue;
        }
        let map = Map::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let (rows, cols) = dims(&name);
        assert_eq!((map.grid.rows(), map.grid.cols()), (rows, cols), "{name}");
        count += 1;
    }
    assert!(count >= 20, "only {count} maps");
}

/// (file, TL->BR length under rule (a)) for every row of INDEX.md that gives one.
fn index_lengths() -> Vec<(String, Option<f64>)> {
    let text = std::fs::read_to_string(dir().join("INDEX.md")).expect("INDEX.md");
    let mut header: Option<Vec<String>> = None;
    let mut rows = Vec::new();
    for line in text.lines().filter(|l| l.starts_with('|')) {
        let cells: Vec<String> = line
            .trim_matches('|')
            .split('|')
            .map(|c| c.trim().to_string())
            .collect();
        match &header {
            None => header = Some(cells),
            Some(h) => {
                if cells.iter().all(|c| c.chars().all(|ch| ch == '-')) {
                    continue;
                }
                let col = h
                    .iter()
                    .position(|c| c == "(a) TL->BR")
                    .expect("(a) TL->BR column");
                let value = &cells[col];
                let length = value.split('/').next().and_then(|v| v.parse().ok());
                rows.push((cells[0].clone(), length));
            }
        }
    }
    rows
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn astar_matches_index_rule_a_lengths() {
    let rows = index_lengths();
    assert!(rows.len() >= 20, "INDEX.md rows: {}", rows.len());
    let mut compared = 0;
    for (file, expected) in rows {
        let map = Map::load(&dir().join(&file)).unwrap_or_else(|e| panic!("{e}"));
        let g = &map.grid;
        let (s, t) = (Pos::new(0, 0), Pos::new(g.rows() - 1, g.cols() - 1));
        let r = plan(Algo::AStar, g, s, t, Diagonal::NoCornerCut);
        match expected {
            // Printed with 4 decimals.
            Some(len) => {
                assert!(r.found, "{file}: not found, INDEX.md says {len}");
                assert!(
                    (r.length - len).abs() < 6e-5,
                    "{file}: {} vs INDEX.md {len}",
                    r.length
                );
                compared += 1;
            }
            None => assert!(!r.found, "{file}: INDEX.md says unreachable"),
        }
    }
    assert!(compared >= 20, "{compared}");
}
