//! The README's key table is the keymap's: it is generated from the one table the
//! workbench's keys, help and hints come from, and this test fails when the README
//! disagrees. `ANTLAB_WRITE_README=1 cargo test --test it readme_keys` writes it.

use antlab::tui::keymap::Keymap;

const BEGIN: &str = "<!-- keys:begin (generated from src/tui/keymap/table.rs; tests/readme_keys.rs checks it) -->\n";
const END: &str = "<!-- keys:end -->";

#[test]
fn the_readme_key_table_is_the_keymap() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/README.md");
    let readme = std::fs::read_to_string(path).expect("README.md");
    let table = Keymap::defaults().markdown();
    let (Some(b), Some(e)) = (readme.find(BEGIN), readme.find(END)) else {
        panic!("README.md has no {BEGIN:?} … {END:?} block for the key table");
    };
    let current = &readme[b + BEGIN.len()..e];
    if current == table {
        return;
    }
    if std::env::var_os("ANTLAB_WRITE_README").is_some() {
        let mut out = readme[..b + BEGIN.len()].to_string();
        out.push_str(&table);
        out.push_str(&readme[e..]);
        std::fs::write(path, out).expect("write README.md");
        return;
    }
    let first = current
        .lines()
        .zip(table.lines())
        .position(|(a, b)| a != b)
        .unwrap_or(current.lines().count().min(table.lines().count()));
    panic!(
        "README.md's key table differs from the keymap at table line {}:\n  README: {:?}\n  keymap: {:?}\n(ANTLAB_WRITE_README=1 cargo test --test it readme_keys rewrites it)",
        first + 1,
        current.lines().nth(first),
        table.lines().nth(first)
    );
}
