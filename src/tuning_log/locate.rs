//! Where a value sits in RON text, so an error found after parsing (an unknown parameter,
//! a change past the end of the run) can name the line and column like a syntax error.
//! ron reports positions only for its own errors and keeps no spans in what it returns,
//! so this reads the text a second time: brackets, commas and `key:` tokens, skipping
//! strings and comments — enough to follow a path such as `changes[2].params[0].old`.

/// One step of a path into RON text.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step<'a> {
    /// The first `name:` inside the current value (at any depth).
    Field(&'a str),
    /// The `i`-th element of the list or tuple that is the current value.
    Index(usize),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Open,
    Close,
    Comma,
    /// An identifier followed by `:`.
    Key,
    /// Anything else: a number, a string, an identifier.
    Atom,
}

#[derive(Clone, Copy, Debug)]
struct Token<'a> {
    kind: Kind,
    text: &'a str,
    /// Brackets open before the token (an opening bracket counts from inside it).
    depth: usize,
    line: usize,
    col: usize,
}

/// Line and column (1-based) of the value `path` leads to: as far as the path can be
/// followed (the last step found), the start of the text when not even the first is.
pub fn position(text: &str, path: &[Step<'_>]) -> (usize, usize) {
    let tokens = tokens(text);
    let mut span = 0..tokens.len();
    let mut at = (1, 1);
    for step in path {
        let Some(next) = follow(&tokens, span.clone(), *step) else {
            break;
        };
        if let Some(t) = tokens.get(next.start) {
            at = (t.line, t.col);
        }
        span = next;
    }
    at
}

/// The tokens of `span` that `step` leads to (a key and its value, or one element).
fn follow(
    tokens: &[Token<'_>],
    span: std::ops::Range<usize>,
    step: Step<'_>,
) -> Option<std::ops::Range<usize>> {
    match step {
        Step::Field(name) => {
            let key = span
                .clone()
                .find(|&i| tokens[i].kind == Kind::Key && tokens[i].text == name)?;
            Some(key..value_end(tokens, key + 1, span.end, tokens[key].depth))
        }
        Step::Index(n) => {
            // The first bracket of the value; its elements sit one level deeper.
            let open = span.clone().find(|&i| tokens[i].kind == Kind::Open)?;
            let depth = tokens[open].depth + 1;
            let mut start = open + 1;
            for _ in 0..n {
                let comma = (start..span.end).find(|&i| {
                    let t = &tokens[i];
                    (t.kind == Kind::Comma && t.depth == depth)
                        || (t.kind == Kind::Close && t.depth < depth)
                })?;
                if tokens[comma].kind == Kind::Close {
                    return None;
                }
                start = comma + 1;
            }
            let first = tokens.get(start)?;
            if first.kind == Kind::Close && first.depth < depth {
                return None;
            }
            Some(start..value_end(tokens, start, span.end, depth))
        }
    }
}

/// Where the value starting at `from` ends: the next comma or closing bracket at `depth`.
fn value_end(tokens: &[Token<'_>], from: usize, end: usize, depth: usize) -> usize {
    (from..end)
        .find(|&i| {
            let t = &tokens[i];
            (t.kind == Kind::Comma && t.depth == depth)
                || (t.kind == Kind::Close && t.depth < depth)
        })
        .unwrap_or(end)
}

fn tokens(text: &str) -> Vec<Token<'_>> {
    let mut out = Vec::new();
    let chars: Vec<(usize, char)> = text.char_indices().collect();
    let (mut line, mut col) = (1usize, 1usize);
    let mut depth = 0usize;
    let mut i = 0;
    // Advances over `n` characters, keeping line and column.
    let advance = |i: &mut usize, n: usize, line: &mut usize, col: &mut usize| {
        for _ in 0..n {
            if let Some(&(_, c)) = chars.get(*i) {
                if c == '\n' {
                    *line += 1;
                    *col = 1;
                } else {
                    *col += 1;
                }
            }
            *i += 1;
        }
    };
    while i < chars.len() {
        let (byte, c) = chars[i];
        let next = chars.get(i + 1).map(|&(_, c)| c);
        let (l, k) = (line, col);
        let mut push = |kind, len_chars: usize, depth| {
            let end = chars.get(i + len_chars).map_or(text.len(), |&(b, _)| b);
            out.push(Token {
                kind,
                text: &text[byte..end],
                depth,
                line: l,
                col: k,
            });
        };
        match c {
            '/' if next == Some('/') => {
                let n = chars[i..].iter().take_while(|&&(_, c)| c != '\n').count();
                advance(&mut i, n, &mut line, &mut col);
            }
            '/' if next == Some('*') => {
                let rest: String = chars[i + 2..].iter().map(|&(_, c)| c).collect();
                let n = rest
                    .find("*/")
                    .map_or(chars.len() - i, |e| rest[..e].chars().count() + 4);
                advance(&mut i, n, &mut line, &mut col);
            }
            '(' | '[' | '{' => {
                push(Kind::Open, 1, depth);
                depth += 1;
                advance(&mut i, 1, &mut line, &mut col);
            }
            ')' | ']' | '}' => {
                depth = depth.saturating_sub(1);
                push(Kind::Close, 1, depth);
                advance(&mut i, 1, &mut line, &mut col);
            }
            ',' => {
                push(Kind::Comma, 1, depth);
                advance(&mut i, 1, &mut line, &mut col);
            }
            '"' => {
                let mut n = 1;
                while let Some(&(_, d)) = chars.get(i + n) {
                    n += 1;
                    match d {
                        '\\' => n += 1,
                        '"' => break,
                        _ => {}
                    }
                }
                push(Kind::Atom, n, depth);
                advance(&mut i, n, &mut line, &mut col);
            }
            c if c.is_whitespace() || c == ':' => advance(&mut i, 1, &mut line, &mut col),
            _ => {
                let n = chars[i..]
                    .iter()
                    .take_while(|&&(_, c)| !(c.is_whitespace() || "()[]{},:\"".contains(c)))
                    .count()
                    .max(1);
                let after = chars[i + n..].iter().find(|&&(_, c)| !c.is_whitespace());
                let is_key = after.is_some_and(|&(_, c)| c == ':');
                push(if is_key { Kind::Key } else { Kind::Atom }, n, depth);
                advance(&mut i, n, &mut line, &mut col);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "// a comment: (with brackets]\n(\n    version: 1,\n    changes: [\n        (at: (iteration: 1, move: 5), what: \"a, b: (c\"),\n        /* skipped, ( */ (at: (iteration: 2, move: 9)),\n    ],\n)\n";

    #[test]
    fn paths_lead_to_keys_and_elements() {
        assert_eq!(position(TEXT, &[Step::Field("version")]), (3, 5));
        assert_eq!(
            position(TEXT, &[Step::Field("changes"), Step::Index(0)]),
            (5, 9)
        );
        assert_eq!(
            position(TEXT, &[Step::Field("changes"), Step::Index(1)]),
            (6, 26)
        );
        assert_eq!(
            position(
                TEXT,
                &[Step::Field("changes"), Step::Index(1), Step::Field("move")]
            ),
            (6, 46)
        );
        assert_eq!(
            position(
                TEXT,
                &[Step::Field("changes"), Step::Index(0), Step::Field("what")]
            ),
            (5, 39)
        );
    }

    #[test]
    fn a_path_that_goes_nowhere_stops_at_the_last_step_found() {
        assert_eq!(
            position(TEXT, &[Step::Field("changes"), Step::Index(7)]),
            (4, 5)
        );
        assert_eq!(position(TEXT, &[Step::Field("nothing")]), (1, 1));
        assert_eq!(position("", &[Step::Index(0)]), (1, 1));
    }
}
