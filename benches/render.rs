//! Drawing one workbench frame of a 60×60 map at 160×50 into a TestBackend: the cost of
//! a frame with the pheromone heat and best path shown, after a few iterations.

use antlab::grid::{Grid, Map, Pos};
use antlab::tui::app::AppSetup;
use antlab::tui::{Action, App, Command, Overlay, export};
use criterion::{Criterion, criterion_group, criterion_main};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use std::hint::black_box;

fn app_60() -> App {
    let mut g = Grid::new(60, 60);
    for r in 0..60 {
        for c in 0..60 {
            if (r * 7 + c * 13) % 11 == 0 && (r, c) != (0, 0) && (r, c) != (59, 59) {
                g.set_blocked(Pos::new(r, c), true);
            }
        }
    }
    let preset = antlab::preset::builtin::builtin("msaaco").expect("shipped");
    let mut setup = AppSetup::bundled(preset);
    let map = Map::new(g, Some(Pos::new(0, 0)), Some(Pos::new(59, 59)));
    setup.problem = antlab::grid::Problem::unsaved(map, "bench60").expect("valid");
    let mut app = App::new(setup).expect("valid");
    app.dispatch(Action::Resize(160, 50));
    app.dispatch(Action::Command(Command::Toggle(Overlay::Heat)));
    app.iterations_now(5);
    app
}

fn bench(c: &mut Criterion) {
    let app = app_60();
    let mut term = match Terminal::new(TestBackend::new(160, 50)) {
        Ok(t) => t,
        Err(never) => match never {},
    };
    c.bench_function("render 60x60 map at 160x50", |b| {
        b.iter(|| {
            let _ = term.draw(|f| antlab::tui::view::draw(black_box(&app), f));
        })
    });
    c.bench_function("render to text 160x50", |b| {
        b.iter(|| export::to_text(&export::render_buffer(black_box(&app), 160, 50)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
