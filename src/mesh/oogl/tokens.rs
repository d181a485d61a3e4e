//! OOGL text as tokens with line numbers: `#` comments dropped, braces and `<` split off,
//! and `appearance { … }` blocks skipped (they have no meaning for Hyperarc).

use super::OoglError;

/// The largest count a header may promise (as for 4OFF): refused before allocating.
pub const MAX_COUNT: usize = 50_000_000;

/// A cursor over a file's tokens.
pub struct Tokens<'a> {
    file: &'a str,
    toks: Vec<(usize, &'a str)>,
    at: usize,
}

fn split_line(line: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in line.char_indices() {
        let special = matches!(c, '{' | '}' | '<');
        if c.is_whitespace() || special {
            if let Some(s) = start.take() {
                out.push(&line[s..i]);
            }
            if special {
                out.push(&line[i..i + 1]);
            }
        } else if start.is_none() {
            start = Some(i);
        }
    }
    if let Some(s) = start {
        out.push(&line[s..]);
    }
    out
}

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
    /// Tokenises `text`; `file` names it in errors.
    pub fn new(file: &'a str, text: &'a str) -> Result<Self, OoglError> {
        let mut toks = Vec::new();
        for (i, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("");
            for t in split_line(line) {
                for n in split_numbers(t) {
                    toks.push((i + 1, n));
                }
            }
        }
        // Drop appearance blocks, nested braces included.
        let mut out = Vec::with_capacity(toks.len());
        let mut k = 0;
        while k < toks.len() {
            if toks[k].1 == "appearance" && toks.get(k + 1).is_some_and(|t| t.1 == "{") {
                let open_line = toks[k].0;
                let mut depth = 0usize;
                k += 1;
                loop {
                    let Some(&(_, t)) = toks.get(k) else {
                        return Err(OoglError::new(
                            file,
                            open_line,
                            "the appearance block is never closed with }",
                        ));
                    };
                    k += 1;
                    if t == "{" {
                        depth += 1;
                    } else if t == "}" {
                        depth -= 1;
                        if depth == 0 {
                            break;
                        }
                    }
                }
            } else {
                out.push(toks[k]);
                k += 1;
            }
        }
        Ok(Self {
            file,
            toks: out,
            at: 0,
        })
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
        self.toks
            .get(self.at)
            .or_else(|| self.toks.last())
            .map_or(0, |t| t.0)
    }

    /// The token `i` places ahead, not consumed.
    pub fn peek_at(&self, i: usize) -> Option<&'a str> {
        self.toks.get(self.at + i).map(|t| t.1)
    }

    /// The next token, not consumed.
    pub fn peek(&self) -> Option<&'a str> {
        self.toks.get(self.at).map(|t| t.1)
    }

    /// The next token, consumed; `expected` says what was wanted if the file ends.
    pub fn next(&mut self, expected: &str) -> Result<(usize, &'a str), OoglError> {
        let t = self.toks.get(self.at).copied().ok_or_else(|| {
            OoglError::new(
                self.file,
                self.line(),
                format!("the file ends early: expected {expected}"),
            )
        })?;
        self.at += 1;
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

    /// Every remaining token grouped by line: (line, tokens), for line-based formats.
    #[must_use]
    pub fn into_lines(self) -> Vec<(usize, Vec<&'a str>)> {
        let mut out: Vec<(usize, Vec<&'a str>)> = Vec::new();
        for &(line, t) in &self.toks[self.at..] {
            match out.last_mut() {
                Some((l, toks)) if *l == line => toks.push(t),
                _ => out.push((line, vec![t])),
            }
        }
        out
    }

    /// The remaining tokens on `line`, consumed.
    pub fn rest_of_line(&mut self, line: usize) -> Vec<&'a str> {
        let mut out = Vec::new();
        while let Some(&(l, t)) = self.toks.get(self.at) {
            if l != line || t == "}" || t == "{" {
                break;
            }
            out.push(t);
            self.at += 1;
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
