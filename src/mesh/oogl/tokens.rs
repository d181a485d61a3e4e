//! OOGL text as tokens with line numbers: `#` comments dropped, braces and `<` split off,
//! and `appearance { … }` blocks skipped (they have no meaning for Hyperarc).

use std::collections::VecDeque;

use super::OoglError;

/// The largest count a header may promise (as for 4OFF): refused before allocating.
pub const MAX_COUNT: usize = 50_000_000;

/// A cursor over a file's tokens, read as a stream: a line is split only when its tokens
/// are needed, and at most a line's tokens plus a few of lookahead are held, so reading a
/// file costs memory for what it builds, not for its tokens.
pub struct Tokens<'a> {
    file: &'a str,
    /// The text not yet split.
    rest: &'a str,
    /// What is left of the line being split (its comment dropped).
    cur: &'a str,
    /// Lines taken from `rest` so far.
    line_no: usize,
    /// The pieces of the last token split (Meshview's run-together numbers), before
    /// `appearance` blocks are dropped.
    raw: VecDeque<(usize, &'a str)>,
    /// Tokens ready to hand out: always at least one while any is left.
    ahead: VecDeque<(usize, &'a str)>,
    /// The line of the last token handed out.
    last_line: usize,
    /// An `appearance` block that never closes: reported where the tokens end.
    error: Option<OoglError>,
}

/// The longest token read: no number, keyword or file name comes near it, and a longer
/// one is a binary or garbled file (refused, rather than echoed or split).
pub const MAX_TOKEN: usize = 4096;

/// Meshview reads numbers with C's scanf, so `0.0-1.0` is two numbers, 0.0 and −1.0;
/// some of its example files rely on that. Splits such a run of number characters before
/// each sign that does not follow an exponent.
fn split_numbers(tok: &str) -> Vec<&str> {
    let numeric = tok
        .chars()
        .all(|c| c.is_ascii_digit() || matches!(c, '.' | '+' | '-' | 'e' | 'E'));
    if !numeric || tok.parse::<f64>().is_ok() {
        return vec![tok];
    }
    let bytes = tok.as_bytes();
    let mut out = Vec::new();
    let mut start = 0;
    for i in 1..bytes.len() {
        if matches!(bytes[i], b'+' | b'-') && !matches!(bytes[i - 1], b'e' | b'E' | b'+' | b'-') {
            out.push(&tok[start..i]);
            start = i;
        }
    }
    out.push(&tok[start..]);
    out
}

impl<'a> Tokens<'a> {
    /// A cursor at the start of `text`; `file` names it in errors. Fails only when the
    /// text holds nothing but an unclosed `appearance` block.
    pub fn new(file: &'a str, text: &'a str) -> Result<Self, OoglError> {
        let mut t = Self {
            file,
            rest: text,
            cur: "",
            line_no: 0,
            raw: VecDeque::new(),
            ahead: VecDeque::new(),
            last_line: 0,
            error: None,
        };
        t.fill(1);
        match t.error.take() {
            Some(e) if t.ahead.is_empty() => Err(e),
            e => {
                t.error = e;
                Ok(t)
            }
        }
    }

    /// The next raw token: braces and `<` split off, comments dropped.
    fn raw_next(&mut self) -> Option<(usize, &'a str)> {
        loop {
            if let Some(t) = self.raw.pop_front() {
                return Some(t);
            }
            if self.error.is_some() {
                return None;
            }
            let cur = self.cur.trim_start();
            if cur.is_empty() {
                if self.rest.is_empty() {
                    self.cur = "";
                    return None;
                }
                let (line, rest) = self.rest.split_once('\n').unwrap_or((self.rest, ""));
                self.rest = rest;
                self.line_no += 1;
                self.cur = line.split('#').next().unwrap_or("");
                continue;
            }
            if cur.starts_with(['{', '}', '<']) {
                self.cur = &cur[1..];
                return Some((self.line_no, &cur[..1]));
            }
            let end = cur
                .find(|c: char| c.is_whitespace() || matches!(c, '{' | '}' | '<'))
                .unwrap_or(cur.len());
            if end > MAX_TOKEN {
                self.error = Some(OoglError::new(
                    self.file,
                    self.line_no,
                    format!(
                        "a word of more than {MAX_TOKEN} characters; no number or keyword is \
                         that long (a binary or garbled file?)"
                    ),
                ));
                return None;
            }
            let (tok, after) = cur.split_at(end);
            self.cur = after;
            for n in split_numbers(tok) {
                self.raw.push_back((self.line_no, n));
            }
        }
    }

    /// The next token after `appearance { … }` blocks (nested braces included) are
    /// dropped; they have no meaning for Hyperarc.
    fn filtered_next(&mut self) -> Option<(usize, &'a str)> {
        // A loop, not a call after each block: a file of a million `appearance {}` must
        // not nest a million calls.
        loop {
            let tok = self.raw_next()?;
            if tok.1 != "appearance" {
                return Some(tok);
            }
            // The `{` may be on a later line.
            match self.raw_next() {
                Some((_, "{")) => {}
                Some(next) => {
                    self.raw.push_front(next);
                    return Some(tok);
                }
                None => return Some(tok),
            }
            let mut depth = 1usize;
            while depth > 0 {
                match self.raw_next() {
                    Some((_, "{")) => depth += 1,
                    Some((_, "}")) => depth -= 1,
                    Some(_) => {}
                    None => {
                        self.error = Some(OoglError::new(
                            self.file,
                            tok.0,
                            "the appearance block is never closed with }",
                        ));
                        return None;
                    }
                }
            }
        }
    }

    /// Reads ahead until `n` tokens are ready or the text ends.
    fn fill(&mut self, n: usize) {
        while self.ahead.len() < n {
            match self.filtered_next() {
                Some(t) => self.ahead.push_back(t),
                None => break,
            }
        }
    }

    /// The error the text ends with, if any (an unclosed `appearance` block).
    pub fn take_error(&mut self) -> Option<OoglError> {
        if self.ahead.is_empty() {
            self.error.take()
        } else {
            None
        }
    }

    /// How many more lines have anything but a comment on them (a bound on the lines of
    /// tokens to come, for refusing a header's promise before allocating).
    #[must_use]
    pub fn lines_left(&self) -> usize {
        let mut pending: Vec<usize> = self.ahead.iter().chain(&self.raw).map(|t| t.0).collect();
        if !self.cur.trim().is_empty() {
            pending.push(self.line_no);
        }
        pending.dedup();
        pending.len()
            + self
                .rest
                .lines()
                .filter(|l| !l.split('#').next().unwrap_or("").trim().is_empty())
                .count()
    }

    /// The file's name, for errors.
    pub fn file(&self) -> &'a str {
        self.file
    }

    /// An error at the current token's line.
    pub fn error(&self, message: impl Into<String>) -> OoglError {
        OoglError::new(self.file, self.line(), message)
    }

    /// The line of the next token (or of the last one at the end).
    pub fn line(&self) -> usize {
        self.ahead.front().map_or(self.last_line, |t| t.0)
    }

    /// The token `i` places ahead, not consumed.
    pub fn peek_at(&mut self, i: usize) -> Option<&'a str> {
        self.fill(i + 1);
        self.ahead.get(i).map(|t| t.1)
    }

    /// The next token, not consumed.
    pub fn peek(&self) -> Option<&'a str> {
        self.ahead.front().map(|t| t.1)
    }

    /// The next token, consumed; `expected` says what was wanted if the file ends.
    pub fn next(&mut self, expected: &str) -> Result<(usize, &'a str), OoglError> {
        let Some(t) = self.ahead.pop_front() else {
            if let Some(e) = self.error.take() {
                return Err(e);
            }
            return Err(OoglError::new(
                self.file,
                self.line(),
                format!("the file ends early: expected {expected}"),
            ));
        };
        self.last_line = t.0;
        self.fill(1);
        Ok(t)
    }

    /// A finite number.
    pub fn number(&mut self, expected: &str) -> Result<f32, OoglError> {
        let (line, t) = self.next(expected)?;
        match t.parse::<f32>() {
            Ok(x) if x.is_finite() => Ok(x),
            Ok(_) => Err(OoglError::new(self.file, line, non_finite(expected, t))),
            Err(_) => Err(OoglError::new(
                self.file,
                line,
                format!("expected {expected}, found {t:?}"),
            )),
        }
    }

    /// `n` finite numbers.
    pub fn numbers(&mut self, n: usize, expected: &str) -> Result<Vec<f32>, OoglError> {
        (0..n).map(|_| self.number(expected)).collect()
    }

    /// An RGBA colour of four numbers (see [`color_from`]).
    pub fn color(&mut self, expected: &str) -> Result<[f32; 4], OoglError> {
        let line = self.line();
        let c = self.numbers(4, expected)?;
        color_from(&c).map_err(|why| OoglError::new(self.file, line, format!("{expected}: {why}")))
    }

    /// A count (a non-negative integer up to [`MAX_COUNT`]).
    pub fn count(&mut self, expected: &str) -> Result<usize, OoglError> {
        let (line, t) = self.next(expected)?;
        let n: usize = t.parse().map_err(|_| {
            OoglError::new(self.file, line, format!("expected {expected}, found {t:?}"))
        })?;
        if n > MAX_COUNT {
            return Err(OoglError::new(
                self.file,
                line,
                format!("{expected} {n} is more than the {MAX_COUNT} Hyperarc reads"),
            ));
        }
        Ok(n)
    }

    /// A vertex index below `n`.
    pub fn index(&mut self, n: usize, what: &str) -> Result<u32, OoglError> {
        let (line, t) = self.next(what)?;
        match t.parse::<u32>() {
            Ok(i) if (i as usize) < n => Ok(i),
            Ok(i) => Err(OoglError::new(
                self.file,
                line,
                format!("{what} refers to vertex {i}, but there are only {n}"),
            )),
            Err(_) => Err(OoglError::new(
                self.file,
                line,
                format!("expected a vertex index in {what}, found {t:?}"),
            )),
        }
    }

    /// The next line's remaining tokens, consumed; `None` at the end (or at an error,
    /// which [`Self::take_error`] then gives), for line-based formats.
    pub fn next_line(&mut self) -> Option<(usize, Vec<&'a str>)> {
        let line = self.ahead.front()?.0;
        let mut out = Vec::new();
        while let Some(&(l, t)) = self.ahead.front() {
            if l != line {
                break;
            }
            out.push(t);
            self.ahead.pop_front();
            self.last_line = l;
            self.fill(1);
        }
        Some((line, out))
    }

    /// The remaining tokens on `line`, consumed.
    pub fn rest_of_line(&mut self, line: usize) -> Vec<&'a str> {
        let mut out = Vec::new();
        while let Some(&(l, t)) = self.ahead.front() {
            if l != line || t == "}" || t == "{" {
                break;
            }
            out.push(t);
            self.ahead.pop_front();
            self.last_line = l;
            self.fill(1);
        }
        out
    }
}

/// A colour as files give it: three or four components (alpha defaults to 1) in 0..1, or
/// in 0..255 when any is above 1. This one rule serves OFF and OOGL alike: a component that
/// is not finite, negative, or above 255 is an error, and the caller names the line.
pub fn color_from(c: &[f32]) -> Result<[f32; 4], String> {
    if c.iter().any(|x| !x.is_finite()) {
        return Err("a colour component is not a finite number".into());
    }
    if c.iter().any(|&x| !(0.0..=255.0).contains(&x)) {
        return Err("a colour component is outside 0..1 (or 0..255)".into());
    }
    let scale = if c.iter().any(|&x| x > 1.0) {
        255.0
    } else {
        1.0
    };
    let get = |i: usize| c.get(i).map_or(1.0, |&x| x / scale);
    Ok([get(0), get(1), get(2), get(3)])
}

/// Why a number token that parsed is still unusable: too large for 32-bit floats, or
/// infinite or NaN as written.
pub fn non_finite(expected: &str, tok: &str) -> String {
    if tok.parse::<f64>().is_ok_and(f64::is_finite) {
        format!("{expected}: {tok} is too large (beyond ±3.4e38, the largest 32-bit float)")
    } else {
        format!("{expected}: {tok} is not a finite number")
    }
}
