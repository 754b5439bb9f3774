//! The test data outside the clone (see `common::shared`) is where the build found it: a
//! folder that appeared or went away since the tests were built is said here, not left to
//! tests that are silently still ignored or that fail on a missing file; and with
//! `ANTLAB_REQUIRE_SHARED=1` (CI) a missing folder fails, so CI runs every test.

use crate::common::shared::{movingai, public_maps};
use std::path::PathBuf;

/// What each data set is, whether the build found it, where it is, the file that shows it
/// is there (build.rs checks the same one) and where it comes from.
fn data_sets() -> [(&'static str, bool, PathBuf, &'static str, &'static str); 2] {
    [
        (
            "MovingAI's benchmarks",
            cfg!(shared_movingai),
            movingai(),
            "arena.map.scen",
            "https://movingai.com/benchmarks/ (maps and their .scen files)",
        ),
        (
            "the public ACO maps",
            cfg!(shared_public_maps),
            public_maps(),
            "INDEX.md",
            "the project's shared data (maps of public ACO repositories, listed in INDEX.md)",
        ),
    ]
}

#[test]
fn found_as_when_built() {
    let required = std::env::var_os("ANTLAB_REQUIRE_SHARED").is_some_and(|v| v == "1");
    for (what, built_with, dir, marker, origin) in data_sets() {
        let here = dir.join(marker).is_file();
        assert!(
            built_with || !required,
            "ANTLAB_REQUIRE_SHARED=1 but {what} were not found when the tests were built: \
             looked for {} (put the folder there or point ANTLAB_SHARED_DIR at the folder \
             holding benchmarks/ and maps-found/; {what} come from {origin})",
            dir.join(marker).display()
        );
        assert!(
            here || !built_with,
            "{what} were in {} when the tests were built and are gone now",
            dir.display()
        );
        assert!(
            built_with || !here,
            "{what} appeared in {} after the tests were built, so the tests that read them \
             are still ignored: `touch build.rs` and run the tests again",
            dir.display()
        );
    }
}
