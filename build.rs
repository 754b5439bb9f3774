//! Finds the test data that lives outside the clone (`../shared/`, or `$ANTLAB_SHARED_DIR`):
//! Sturtevant's MovingAI benchmarks and the public ACO maps. The tests that read them are
//! compiled as ignored when they are absent (cfg `shared_movingai`, `shared_public_maps`),
//! so a clone on its own passes `cargo test` and libtest counts what it skipped; the
//! folder's path reaches the tests as `env!("ANTLAB_SHARED")`. Nothing of this enters the
//! program itself.

use std::path::PathBuf;

/// (cfg, folder under the shared directory, a file that must be in it).
const DATA: [(&str, &str, &str); 2] = [
    ("shared_movingai", "benchmarks/movingai", "arena.map.scen"),
    ("shared_public_maps", "maps-found", "INDEX.md"),
];

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rerun-if-env-changed=ANTLAB_SHARED_DIR");
    let manifest = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let shared = match std::env::var_os("ANTLAB_SHARED_DIR") {
        Some(dir) if !dir.is_empty() => manifest.join(dir),
        _ => manifest.join("../shared"),
    };
    println!("cargo::rustc-env=ANTLAB_SHARED={}", shared.display());
    for (cfg, folder, file) in DATA {
        println!("cargo::rustc-check-cfg=cfg({cfg})");
        let dir = shared.join(folder);
        if dir.join(file).is_file() {
            println!("cargo::rustc-cfg={cfg}");
            // Only a folder that exists is watched: cargo treats a missing path as changed
            // on every build, which would rebuild the crate each time. A folder added after
            // the build is reported by the test `shared_data::found_as_when_built`.
            println!("cargo::rerun-if-changed={}", dir.display());
        }
    }
}
