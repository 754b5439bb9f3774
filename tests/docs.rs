//! The README and docs/ say what the code does. The parts that describe code are generated
//! from it, between `<!-- generated:NAME begin … -->` and `<!-- generated:NAME end -->`:
//! the key table (the keymap), the parameter table (the registry), the command-line
//! reference (clap, through `antlab man --markdown`) and the README's frame (`antlab
//! render`). Each test here fails when its page is stale;
//! `ANTLAB_WRITE_DOCS=1 cargo test --release --test it docs::` rewrites them all.
//! The other tests hold the README to its promises: short, starting with the two first
//! commands, the test command the one CI runs, every link pointing somewhere.

use crate::common::cli::{antlab, stderr, stdout};
use crate::common::root;
use antlab::tui::keymap::Keymap;
use std::collections::BTreeSet;
use std::path::Path;

const WRITE: &str = "ANTLAB_WRITE_DOCS";

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

/// Where the generated block `name` of `text` is: the begin marker's line (its text), and
/// the byte range of the block's content between the markers.
fn block(text: &str, rel: &str, name: &str) -> (String, std::ops::Range<usize>) {
    let begin = format!("<!-- generated:{name} begin");
    let end = format!("<!-- generated:{name} end -->");
    let b = text
        .find(&begin)
        .unwrap_or_else(|| panic!("{rel} has no {begin:?} … {end:?} block"));
    let line_end = b + text[b..].find('\n').expect("a line after the begin marker") + 1;
    let e = text[line_end..]
        .find(&end)
        .map(|e| line_end + e)
        .unwrap_or_else(|| panic!("{rel}: {begin:?} has no {end:?} after it"));
    (text[b..line_end - 1].to_string(), line_end..e)
}

/// Checks that the block `name` of the page `rel` is `want`, or (with `ANTLAB_WRITE_DOCS`
/// set) writes it. A stale block fails naming its first differing line.
fn generated(rel: &str, name: &str, want: &str) {
    let text = read(rel);
    let (_, range) = block(&text, rel, name);
    let current = &text[range.clone()];
    if current == want {
        return;
    }
    if std::env::var_os(WRITE).is_some() {
        let out = format!("{}{want}{}", &text[..range.start], &text[range.end..]);
        std::fs::write(root().join(rel), out).expect("write the page");
        return;
    }
    let first = current
        .lines()
        .zip(want.lines())
        .position(|(a, b)| a != b)
        .unwrap_or(current.lines().count().min(want.lines().count()));
    panic!(
        "{rel}'s {name} block is stale at its line {}:\n  page: {:?}\n  code: {:?}\n\
         ({WRITE}=1 cargo test --release --test it docs:: rewrites it)",
        first + 1,
        current.lines().nth(first),
        want.lines().nth(first)
    );
}

#[test]
fn the_key_table_in_docs_is_the_keymap() {
    generated("docs/workbench.md", "keys", &Keymap::defaults().markdown());
}

/// Every registry name is listed with its range, default and meaning.
#[test]
fn the_parameter_table_in_docs_is_the_registry() {
    let table = antlab::colony::registry::markdown_table();
    for name in antlab::colony::Config::NAMES {
        assert!(
            table.contains(&format!("| `{name}` |")),
            "the generated table leaves out `{name}`"
        );
    }
    generated("docs/parameters.md", "parameters", &table);
}

#[test]
fn the_cli_reference_in_docs_is_clap() {
    let out = antlab(&["man", "--markdown"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let reference = stdout(&out);
    for sub in ["tui", "run", "tune", "render", "completions", "man"] {
        assert!(
            reference.contains(&format!("\n## antlab {sub}\n")),
            "`antlab man --markdown` has no section for `antlab {sub}`"
        );
    }
    generated("docs/cli.md", "cli", &reference);
}

/// The frame in the README is what the command in its begin marker prints.
#[test]
fn the_readme_frame_is_what_render_prints() {
    let readme = read("README.md");
    let (marker, _) = block(&readme, "README.md", "frame");
    let command = marker
        .split_once('(')
        .and_then(|(_, rest)| rest.split_once(')'))
        .map(|(command, _)| command)
        .expect("the frame's marker names its command in parentheses");
    let args: Vec<&str> = command
        .strip_prefix("antlab ")
        .expect("the frame's command is an antlab command")
        .split_whitespace()
        .collect();
    assert_eq!(
        args.first(),
        Some(&"render"),
        "the frame comes from antlab render"
    );
    let out = antlab(&args);
    assert!(out.status.success(), "{command}: {}", stderr(&out));
    let frame = stdout(&out);
    assert!(frame.lines().count() >= 24, "{command} printed no frame");
    generated("README.md", "frame", &format!("```text\n{frame}```\n"));
}

/// The `sh` block under "First commands": its commands, comments cut off.
fn first_commands(readme: &str) -> Vec<String> {
    let section = readme
        .split("\n## First commands\n")
        .nth(1)
        .expect("README.md has a `## First commands` section");
    let block = section
        .split("```sh\n")
        .nth(1)
        .and_then(|b| b.split("```").next())
        .expect("a ```sh block in First commands");
    block
        .lines()
        .map(|l| l.split(" #").next().unwrap_or(l).trim().to_string())
        .filter(|l| !l.is_empty())
        .collect()
}

#[test]
fn the_readme_starts_with_the_two_first_commands_and_ci_runs_its_test_command() {
    let readme = read("README.md");
    let commands = first_commands(&readme);
    assert_eq!(
        commands.len(),
        2,
        "First commands holds two commands: {commands:?}"
    );
    assert_eq!(commands[0], "cargo run --release");
    assert!(commands[1].starts_with("cargo test"), "{commands:?}");
    let ci = read(".ci/run");
    assert!(
        ci.lines().any(|l| l.trim() == commands[1]),
        ".ci/run does not run the README's test command `{}`",
        commands[1]
    );
    let first_section = readme
        .lines()
        .find(|l| l.starts_with("## "))
        .expect("a section");
    assert!(
        ["## First commands", "## Install"].contains(&first_section),
        "the README opens with {first_section:?}, not the first commands or the install"
    );
}

#[test]
fn the_readme_is_at_most_250_lines() {
    let lines = read("README.md").lines().count();
    assert!(
        lines <= 250,
        "README.md has {lines} lines; reference material goes into docs/"
    );
}

/// GitHub's anchor for a heading: lower case, punctuation dropped but `-` and `_`,
/// spaces to `-`.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The text outside fenced code blocks (links there are code, not links).
fn prose(text: &str) -> String {
    let mut fenced = false;
    let mut out = String::new();
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if !fenced {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

fn anchors(text: &str) -> BTreeSet<String> {
    prose(text)
        .lines()
        .filter_map(|l| {
            l.trim_start_matches('#')
                .strip_prefix(' ')
                .filter(|_| l.starts_with('#'))
        })
        .map(slug)
        .collect()
}

/// The targets of the inline links `[text](target)` in `text`.
fn links(text: &str) -> Vec<String> {
    let prose = prose(text);
    let mut out = Vec::new();
    let mut rest = prose.as_str();
    while let Some(i) = rest.find("](") {
        rest = &rest[i + 2..];
        if let Some(j) = rest.find(')') {
            out.push(rest[..j].to_string());
        }
    }
    out
}

/// The pages the README and docs/ are made of.
fn pages() -> Vec<String> {
    let mut pages = vec!["README.md".to_string()];
    let mut docs: Vec<String> = std::fs::read_dir(root().join("docs"))
        .expect("a docs folder")
        .map(|e| {
            format!(
                "docs/{}",
                e.expect("an entry").file_name().to_string_lossy()
            )
        })
        .filter(|n| n.ends_with(".md"))
        .collect();
    docs.sort();
    pages.extend(docs);
    pages
}

#[test]
fn every_link_of_the_readme_and_docs_points_at_a_file_and_heading() {
    let mut broken = Vec::new();
    for page in pages() {
        let text = read(&page);
        let dir = Path::new(&page).parent().unwrap_or(Path::new(""));
        for link in links(&text) {
            if link.contains("://") || link.starts_with("mailto:") {
                continue;
            }
            let (file, anchor) = link.split_once('#').unwrap_or((&link, ""));
            let target = if file.is_empty() {
                page.clone()
            } else {
                dir.join(file).to_string_lossy().into_owned()
            };
            let path = root().join(&target);
            if !path.exists() {
                broken.push(format!("{page}: ({link}): no file {target}"));
                continue;
            }
            if !anchor.is_empty() {
                let headings = anchors(&std::fs::read_to_string(&path).expect("a page"));
                if !headings.contains(anchor) {
                    broken.push(format!(
                        "{page}: ({link}): {target} has no heading #{anchor}"
                    ));
                }
            }
        }
    }
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}

#[test]
fn every_docs_page_is_linked_from_the_readme() {
    let readme = read("README.md");
    let linked: BTreeSet<String> = links(&readme)
        .into_iter()
        .map(|l| l.split('#').next().unwrap_or("").to_string())
        .collect();
    let missing: Vec<String> = pages()
        .into_iter()
        .skip(1)
        .filter(|p| !linked.contains(p))
        .collect();
    assert!(missing.is_empty(), "README.md does not link {missing:?}");
}

#[test]
fn the_link_checker_sees_a_broken_link_and_a_missing_heading() {
    let text = "# A page\n\nSee [this](#a-page), [that](#nowhere) and [x](y.md).\n\n```\n[code](z.md)\n```\n";
    assert_eq!(links(text), ["#a-page", "#nowhere", "y.md"]);
    assert!(anchors(text).contains("a-page"));
    assert!(!anchors(text).contains("nowhere"));
    assert_eq!(
        slug("The tuning log, and replaying it headless"),
        "the-tuning-log-and-replaying-it-headless"
    );
}
