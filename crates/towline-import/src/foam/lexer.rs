//! A reader of OpenFOAM's file format: the `FoamFile` header, tokens (words, strings, punctuation,
//! `//` and `/* */` comments) and lists in every form OpenFOAM writes them:
//!
//! - ASCII `N ( e0 e1 … )`, on one line (`3(1 2 3)`) or many, or without the size (`( … )`);
//! - uniform `N{e}` (all N elements equal; ASCII or binary files);
//! - binary `N(<raw bytes>)`, `N · size` bytes straight after `(`, in binary files for lists of
//!   labels, scalars and vectors. Sizes come from the header's `arch` entry
//!   (`"LSB;label=32;scalar=64"` by default: little-endian, 32-bit labels, 64-bit scalars).
//!
//! Errors give the file and line (for text) or byte offset (inside binary blocks). A file that
//! ends early is reported as truncated, with where it ends and, inside a list, how many of the
//! entries its size announced were there (`truncated: list of 100 entries ends after 40`).
//! Sizes are checked against the data before anything is allocated for them; a uniform list
//! `N{e}`, whose data are one element, may hold at most [`MAX_UNIFORM`] entries.

use crate::error::{ImportError, Location, Result};
use std::collections::HashMap;
use std::path::Path;
use towline_core::Vec3;

/// The most entries a uniform list `N{e}` may expand to (2²⁰): its data are one element, so its
/// size cannot be checked against the file, and expanding a mistyped size would claim memory
/// for nothing. OpenFOAM writes such lists only for short lists of equal entries (a one-cell
/// mesh's `owner`, `6{0}`); uniform fields it writes as `uniform (x y z)`, which has no size.
pub const MAX_UNIFORM: usize = 1 << 20;

/// One token of an OpenFOAM file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Token<'a> {
    /// `( ) { } [ ] ;`
    Punct(u8),
    /// A word or number.
    Word(&'a str),
    /// A double-quoted string (without the quotes).
    Str(&'a str),
}

/// The header's `FoamFile` dictionary and what follows from it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Header {
    /// The raw entries (`version`, `format`, `class`, `arch`, `object`, `note`, ...).
    pub entries: HashMap<String, String>,
    /// `format binary;`
    pub binary: bool,
    /// Label size in bytes (4 or 8).
    pub label_bytes: usize,
    /// Scalar size in bytes (4 or 8).
    pub scalar_bytes: usize,
    /// `MSB` in `arch`.
    pub big_endian: bool,
}

impl Header {
    /// The `class` entry, or "".
    pub fn class(&self) -> &str {
        self.entries.get("class").map(String::as_str).unwrap_or("")
    }

    /// A count from the `note` entry, which OpenFOAM writes into `owner` and `neighbour` as
    /// `"nPoints:27 nCells:8 nFaces:36 nInternalFaces:12"`: the value of `key` (e.g. `nCells`),
    /// `None` when the note does not give it as a number.
    pub fn note_count(&self, key: &str) -> Option<usize> {
        let note = self.entries.get("note")?;
        note.split(|c: char| c.is_whitespace() || c == '"')
            .find_map(|part| part.strip_prefix(key).and_then(|v| v.strip_prefix(':')))
            .and_then(|v| v.parse().ok())
    }
}

/// A cursor over one OpenFOAM file's bytes.
pub struct FoamReader<'a> {
    path: &'a Path,
    bytes: &'a [u8],
    pos: usize,
    line: usize,
    /// The header, once read.
    pub header: Header,
}

fn is_punct(b: u8) -> bool {
    matches!(b, b'(' | b')' | b'{' | b'}' | b'[' | b']' | b';')
}

impl<'a> FoamReader<'a> {
    /// A reader of `bytes`, the contents of `path`.
    pub fn new(path: &'a Path, bytes: &'a [u8]) -> Self {
        Self { path, bytes, pos: 0, line: 1, header: Header { label_bytes: 4, scalar_bytes: 8, ..Header::default() } }
    }

    /// An error at the current line.
    pub fn error(&self, message: impl Into<String>) -> ImportError {
        ImportError::parse(self.path, Location::Line(self.line), message)
    }

    /// Whether the whole file has been read.
    pub fn at_end(&self) -> bool {
        self.pos >= self.bytes.len()
    }

    /// A truncated file: the end came where `what` was expected.
    fn truncated(&self, what: &str) -> ImportError {
        ImportError::truncated(self.path, Location::Line(self.line), format!("the file ends at line {}, expected {what}", self.line))
    }

    /// A list that the end of the file cut short after `got` entries; `n` is its announced size.
    fn truncated_list(&self, what: &str, n: Option<usize>, got: usize) -> ImportError {
        let message = match n {
            Some(n) => format!("{what}: list of {n} entries ends after {got} (the file ends at line {})", self.line),
            None => format!("{what}: the list ends after {got} entries without its ')' (the file ends at line {})", self.line),
        };
        ImportError::truncated(self.path, Location::Line(self.line), message)
    }

    /// `err`, or when it came from the end of the file, a truncated-list error.
    fn in_list(&self, err: ImportError, what: &str, n: Option<usize>, got: usize) -> ImportError {
        if self.at_end() {
            self.truncated_list(what, n, got)
        } else {
            err
        }
    }

    fn skip_space(&mut self) {
        while self.pos < self.bytes.len() {
            let b = self.bytes[self.pos];
            if b == b'\n' {
                self.line += 1;
                self.pos += 1;
            } else if b.is_ascii_whitespace() {
                self.pos += 1;
            } else if b == b'/' && self.bytes.get(self.pos + 1) == Some(&b'/') {
                while self.pos < self.bytes.len() && self.bytes[self.pos] != b'\n' {
                    self.pos += 1;
                }
            } else if b == b'/' && self.bytes.get(self.pos + 1) == Some(&b'*') {
                self.pos += 2;
                while self.pos < self.bytes.len() && !(self.bytes[self.pos] == b'*' && self.bytes.get(self.pos + 1) == Some(&b'/')) {
                    if self.bytes[self.pos] == b'\n' {
                        self.line += 1;
                    }
                    self.pos += 1;
                }
                self.pos = (self.pos + 2).min(self.bytes.len());
            } else {
                break;
            }
        }
    }

    /// Where the reader is (to come back with [`FoamReader::set_position`]).
    pub fn position(&self) -> (usize, usize) {
        (self.pos, self.line)
    }

    /// Returns to a position given by [`FoamReader::position`].
    pub fn set_position(&mut self, at: (usize, usize)) {
        (self.pos, self.line) = at;
    }

    /// The next token, or `None` at the end of the file.
    pub fn next_token(&mut self) -> Result<Option<Token<'a>>> {
        self.skip_space();
        let Some(&b) = self.bytes.get(self.pos) else { return Ok(None) };
        if is_punct(b) {
            self.pos += 1;
            return Ok(Some(Token::Punct(b)));
        }
        if b == b'"' {
            let start = self.pos + 1;
            let mut i = start;
            while i < self.bytes.len() && self.bytes[i] != b'"' {
                if self.bytes[i] == b'\\' {
                    i += 1;
                }
                if self.bytes.get(i) == Some(&b'\n') {
                    self.line += 1;
                }
                i += 1;
            }
            if i >= self.bytes.len() {
                return Err(self.error("unterminated string"));
            }
            self.pos = i + 1;
            return Ok(Some(Token::Str(self.utf8(start, i)?)));
        }
        let start = self.pos;
        while self.pos < self.bytes.len() {
            let c = self.bytes[self.pos];
            if c.is_ascii_whitespace()
                || is_punct(c)
                || c == b'"'
                || (c == b'/' && matches!(self.bytes.get(self.pos + 1), Some(b'/') | Some(b'*')))
            {
                break;
            }
            self.pos += 1;
        }
        Ok(Some(Token::Word(self.utf8(start, self.pos)?)))
    }

    fn utf8(&self, a: usize, b: usize) -> Result<&'a str> {
        std::str::from_utf8(&self.bytes[a..b]).map_err(|_| self.error("text is not valid UTF-8 (a binary file read as ASCII?)"))
    }

    /// The next token, which must exist.
    pub fn expect_token(&mut self, what: &str) -> Result<Token<'a>> {
        self.next_token()?.ok_or_else(|| self.truncated(what))
    }

    /// Consumes the punctuation `c` or fails.
    pub fn expect_punct(&mut self, c: u8, context: &str) -> Result<()> {
        match self.expect_token(&format!("'{}'", c as char))? {
            Token::Punct(p) if p == c => Ok(()),
            t => Err(self.error(format!("expected '{}' {context}, found {}", c as char, show(&t)))),
        }
    }

    /// The next word, which must exist.
    pub fn expect_word(&mut self, what: &str) -> Result<&'a str> {
        match self.expect_token(what)? {
            Token::Word(w) => Ok(w),
            t => Err(self.error(format!("expected {what}, found {}", show(&t)))),
        }
    }

    /// Reads the `FoamFile { ... }` header (if the file has one) and sets the binary layout.
    pub fn read_header(&mut self) -> Result<()> {
        let save = (self.pos, self.line);
        match self.next_token()? {
            Some(Token::Word("FoamFile")) => {}
            _ => {
                (self.pos, self.line) = save;
                return Ok(());
            }
        }
        self.expect_punct(b'{', "after FoamFile")?;
        loop {
            let key = match self.expect_token("a header entry or '}'")? {
                Token::Punct(b'}') => break,
                Token::Word(w) => w.to_string(),
                t => return Err(self.error(format!("expected a header key, found {}", show(&t)))),
            };
            let mut value = String::new();
            loop {
                match self.expect_token("';'")? {
                    Token::Punct(b';') => break,
                    Token::Word(w) | Token::Str(w) => {
                        if !value.is_empty() {
                            value.push(' ');
                        }
                        value.push_str(w);
                    }
                    Token::Punct(p) => value.push(p as char),
                }
            }
            self.header.entries.insert(key, value);
        }
        let h = &mut self.header;
        h.binary = match h.entries.get("format").map(String::as_str) {
            Some("binary") => true,
            Some("ascii") | None => false,
            Some(other) => {
                return Err(ImportError::parse(self.path, Location::Key("FoamFile.format".into()), format!("unknown format '{other}'")))
            }
        };
        if let Some(arch) = h.entries.get("arch") {
            for part in arch.split(';') {
                let part = part.trim();
                if part == "MSB" {
                    h.big_endian = true;
                } else if let Some(n) = part.strip_prefix("label=") {
                    h.label_bytes = parse_bits(n).ok_or_else(|| {
                        ImportError::parse(self.path, Location::Key("FoamFile.arch".into()), format!("label size '{n}' (32 or 64)"))
                    })?;
                } else if let Some(n) = part.strip_prefix("scalar=") {
                    h.scalar_bytes = parse_bits(n).ok_or_else(|| {
                        ImportError::parse(self.path, Location::Key("FoamFile.arch".into()), format!("scalar size '{n}' (32 or 64)"))
                    })?;
                }
            }
        }
        Ok(())
    }

    /// Skips one dictionary entry's value: tokens up to the `;` that ends it, or a `{ ... }` block.
    /// A `nonuniform List<T>` value is skipped as a list, so that binary data inside it (a
    /// boundary condition's `refValue`, say) are not read as tokens.
    pub fn skip_entry(&mut self) -> Result<()> {
        let mut depth = 0i32;
        loop {
            match self.expect_token("the end of an entry")? {
                Token::Word("nonuniform") => {
                    let save = (self.pos, self.line);
                    match self.next_token()? {
                        Some(Token::Word(ty)) if ty.starts_with("List<") => self.skip_typed_list(ty)?,
                        _ => (self.pos, self.line) = save,
                    }
                }
                Token::Punct(b'{') | Token::Punct(b'(') | Token::Punct(b'[') => depth += 1,
                Token::Punct(b'}') | Token::Punct(b')') | Token::Punct(b']') => {
                    depth -= 1;
                    if depth == 0 {
                        // A sub-dictionary ends at its brace; a list value goes on to its ';'.
                        let save = (self.pos, self.line);
                        if self.next_token()? != Some(Token::Punct(b';')) {
                            (self.pos, self.line) = save;
                            return Ok(());
                        }
                        return Ok(());
                    }
                    if depth < 0 {
                        return Err(self.error("unbalanced closing bracket"));
                    }
                }
                Token::Punct(b';') if depth == 0 => return Ok(()),
                _ => {}
            }
        }
    }

    /// Skips a list whose elements are of OpenFOAM type `ty` (`List<scalar>`, `List<vector>`, ...):
    /// binary blocks by their size, ASCII and uniform lists by their tokens.
    pub fn skip_typed_list(&mut self, ty: &str) -> Result<()> {
        let what = format!("a {ty}");
        let (n, form) = self.list_start(&what)?;
        let inner = ty.trim_start_matches("List<").trim_end_matches('>');
        let element = match inner {
            "scalar" | "sphericalTensor" => Some(self.header.scalar_bytes),
            "vector" => Some(3 * self.header.scalar_bytes),
            "symmTensor" => Some(6 * self.header.scalar_bytes),
            "tensor" => Some(9 * self.header.scalar_bytes),
            "label" => Some(self.header.label_bytes),
            _ => None,
        };
        if let (ListForm::Ascii, Some(n), true) = (form, n, self.header.binary) {
            let size = element.ok_or_else(|| self.error(format!("cannot skip a binary {ty}: unknown element size")))?;
            self.binary_block(n, size, &what)?;
            return Ok(());
        }
        // ASCII `N( … )` or uniform `N{ … }`: tokens to the closing bracket.
        let mut depth = 1i32;
        loop {
            match self.expect_token(&what)? {
                Token::Punct(b'{') | Token::Punct(b'(') | Token::Punct(b'[') => depth += 1,
                Token::Punct(b'}') | Token::Punct(b')') | Token::Punct(b']') => {
                    depth -= 1;
                    if depth == 0 {
                        return Ok(());
                    }
                }
                _ => {}
            }
        }
    }

    /// Skips to the end of the current line (a `#include`-style directive).
    pub fn skip_line(&mut self) {
        while self.pos < self.bytes.len() && self.bytes[self.pos] != b'\n' {
            self.pos += 1;
        }
    }

    /// The start of a list: its size (if given) and how its elements follow.
    fn list_start(&mut self, what: &str) -> Result<(Option<usize>, ListForm)> {
        match self.expect_token(what)? {
            Token::Punct(b'(') => Ok((None, ListForm::Ascii)),
            Token::Word(w) => {
                let n: usize = w.parse().map_err(|_| self.error(format!("expected the size of {what}, found '{w}'")))?;
                if n > crate::dataset::MAX_ITEMS {
                    return Err(self.error(format!("{what}: list size {n} is beyond the supported {}", crate::dataset::MAX_ITEMS)));
                }
                self.skip_space();
                match self.bytes.get(self.pos) {
                    Some(b'(') => {
                        self.pos += 1;
                        Ok((Some(n), ListForm::Ascii))
                    }
                    Some(b'{') if n > MAX_UNIFORM => {
                        Err(self.error(format!("{what}: uniform list of {n} entries is beyond the supported {MAX_UNIFORM}")))
                    }
                    Some(b'{') => {
                        self.pos += 1;
                        Ok((Some(n), ListForm::Uniform))
                    }
                    None => Err(self.truncated(&format!("'(' or '{{' after the size {n} of {what}"))),
                    _ => Err(self.error(format!("expected '(' or '{{' after the size {n} of {what}"))),
                }
            }
            t => Err(self.error(format!("expected {what}, found {}", show(&t)))),
        }
    }

    /// Reads `n · size` raw bytes and the closing `)`.
    fn binary_block(&mut self, n: usize, size: usize, what: &str) -> Result<&'a [u8]> {
        let len = n.checked_mul(size).ok_or_else(|| self.error(format!("{what}: size {n} overflows")))?;
        let start = self.pos;
        let Some(block) = self.bytes.get(start..start + len) else {
            let left = self.bytes.len() - start;
            return Err(ImportError::truncated(
                self.path,
                Location::Byte(start),
                format!(
                    "{what}: binary list of {n} entries needs {len} bytes, the file has {left} left: list of {n} entries ends after {}",
                    left / size.max(1)
                ),
            ));
        };
        self.pos += len;
        if self.bytes.get(self.pos).is_none() {
            return Err(ImportError::truncated(
                self.path,
                Location::Byte(self.pos),
                format!("{what}: the file ends after the {n} binary entries, without the list's ')'"),
            ));
        }
        if self.bytes.get(self.pos) != Some(&b')') {
            return Err(ImportError::parse(
                self.path,
                Location::Byte(self.pos),
                format!("{what}: no ')' after {n} binary elements of {size} bytes (label or scalar size differs from the header's arch?)"),
            ));
        }
        self.pos += 1;
        Ok(block)
    }

    fn number(&self, w: &str, what: &str) -> Result<f64> {
        w.parse::<f64>().map_err(|_| self.error(format!("expected a number in {what}, found '{w}'")))
    }

    fn label(&self, w: &str, what: &str) -> Result<i64> {
        w.parse::<i64>().map_err(|_| self.error(format!("expected an integer label in {what}, found '{w}'")))
    }

    /// Reads a list of labels.
    pub fn read_label_list(&mut self, what: &str) -> Result<Vec<i64>> {
        let lb = self.header.label_bytes;
        self.read_number_list(what, "a label", lb, decode_int, Self::label)
    }

    /// Reads a list of scalars.
    pub fn read_scalar_list(&mut self, what: &str) -> Result<Vec<f64>> {
        let sb = self.header.scalar_bytes;
        self.read_number_list(what, "a number", sb, decode_float, Self::number)
    }

    /// A list of single numbers in any form (`N{x}`, binary `N(<bytes>)` of `size`-byte
    /// entries read by `decode`, or ASCII words read by `parse`); `kind` names an entry in errors.
    fn read_number_list<T: Copy>(
        &mut self,
        what: &str,
        kind: &str,
        size: usize,
        decode: fn(&[u8], bool) -> T,
        parse: fn(&Self, &str, &str) -> Result<T>,
    ) -> Result<Vec<T>> {
        let (n, form) = self.list_start(what)?;
        match (form, n) {
            (ListForm::Uniform, Some(n)) => {
                let v = self.expect_word(what)?;
                let v = parse(self, v, what)?;
                self.expect_punct(b'}', &format!("closing the uniform {what}"))?;
                Ok(vec![v; n])
            }
            (ListForm::Ascii, Some(n)) if self.header.binary => {
                let big = self.header.big_endian;
                let block = self.binary_block(n, size, what)?;
                Ok(block.chunks_exact(size).map(|c| decode(c, big)).collect())
            }
            _ => {
                let mut out = Vec::with_capacity(n.unwrap_or(0).min(self.bytes.len() - self.pos));
                loop {
                    match self.next_token()? {
                        None => return Err(self.truncated_list(what, n, out.len())),
                        Some(Token::Punct(b')')) => break,
                        Some(Token::Word(w)) => out.push(parse(self, w, what)?),
                        Some(t) => return Err(self.error(format!("expected {kind} in {what}, found {}", show(&t)))),
                    }
                }
                check_count(self, n, out.len(), what)?;
                Ok(out)
            }
        }
    }

    /// Reads one ASCII scalar.
    pub fn read_scalar(&mut self, what: &str) -> Result<f64> {
        let w = self.expect_word(what)?;
        self.number(w, what)
    }

    /// Reads one ASCII vector `(x y z)`.
    pub fn read_vector(&mut self, what: &str) -> Result<Vec3> {
        self.expect_punct(b'(', &format!("opening a vector in {what}"))?;
        let mut v = Vec3::zeros();
        for k in 0..3 {
            match self.expect_token(what)? {
                Token::Word(w) => v[k] = self.number(w, what)?,
                Token::Punct(b')') => return Err(self.error(format!("a vector in {what} has {k} components, 3 expected"))),
                t => return Err(self.error(format!("expected a number in {what}, found {}", show(&t)))),
            }
        }
        self.expect_punct(b')', &format!("closing a vector in {what} (3 components expected)"))?;
        Ok(v)
    }

    /// Reads a list of vectors.
    pub fn read_vector_list(&mut self, what: &str) -> Result<Vec<Vec3>> {
        let (n, form) = self.list_start(what)?;
        match (form, n) {
            (ListForm::Uniform, Some(n)) => {
                let v = self.read_vector(what)?;
                self.expect_punct(b'}', &format!("closing the uniform {what}"))?;
                Ok(vec![v; n])
            }
            (ListForm::Ascii, Some(n)) if self.header.binary => {
                let sb = self.header.scalar_bytes;
                let big = self.header.big_endian;
                let block = self.binary_block(n, 3 * sb, what)?;
                let s: Vec<f64> = block.chunks_exact(sb).map(|c| decode_float(c, big)).collect();
                Ok(s.chunks_exact(3).map(|c| Vec3::new(c[0], c[1], c[2])).collect())
            }
            _ => {
                let mut out = Vec::with_capacity(n.unwrap_or(0).min(self.bytes.len() - self.pos));
                loop {
                    let save = (self.pos, self.line);
                    match self.next_token()? {
                        None => return Err(self.truncated_list(what, n, out.len())),
                        Some(Token::Punct(b')')) => break,
                        Some(Token::Punct(b'(')) => {
                            (self.pos, self.line) = save;
                            let v = self.read_vector(what).map_err(|e| self.in_list(e, what, n, out.len()))?;
                            out.push(v);
                        }
                        Some(t) => return Err(self.error(format!("expected a vector '(x y z)' in {what}, found {}", show(&t)))),
                    }
                }
                check_count(self, n, out.len(), what)?;
                Ok(out)
            }
        }
    }

    /// Reads an ASCII `faceList`: a list of label lists. Returns CSR offsets and labels.
    pub fn read_face_list(&mut self, what: &str) -> Result<(Vec<usize>, Vec<i64>)> {
        let (n, form) = self.list_start(what)?;
        let mut offsets = vec![0usize];
        let mut labels = Vec::new();
        if form == ListForm::Uniform {
            let f = self.read_label_list(what)?;
            self.expect_punct(b'}', &format!("closing the uniform {what}"))?;
            if n.unwrap_or(0).saturating_mul(f.len()) > MAX_UNIFORM {
                return Err(self.error(format!(
                    "{what}: a uniform list of {} faces of {} points is beyond the supported {MAX_UNIFORM} labels",
                    n.unwrap_or(0),
                    f.len()
                )));
            }
            for _ in 0..n.unwrap_or(0) {
                labels.extend_from_slice(&f);
                offsets.push(labels.len());
            }
            return Ok((offsets, labels));
        }
        loop {
            let save = (self.pos, self.line);
            match self.next_token()? {
                None => return Err(self.truncated_list(what, n, offsets.len() - 1)),
                Some(Token::Punct(b')')) => break,
                Some(_) => {
                    (self.pos, self.line) = save;
                    let f = self.read_label_list(what).map_err(|e| self.in_list(e, what, n, offsets.len() - 1))?;
                    labels.extend_from_slice(&f);
                    offsets.push(labels.len());
                }
            }
        }
        check_count(self, n, offsets.len() - 1, what)?;
        Ok((offsets, labels))
    }

    /// Reads a `faceCompactList`: the offsets list, then the flat labels list.
    pub fn read_face_compact_list(&mut self, what: &str) -> Result<(Vec<usize>, Vec<i64>)> {
        let offsets = self.read_label_list(&format!("{what} (offsets)"))?;
        let labels = self.read_label_list(&format!("{what} (point labels)"))?;
        let mut out = Vec::with_capacity(offsets.len());
        let mut last = 0i64;
        for (i, &o) in offsets.iter().enumerate() {
            if o < last || o as usize > labels.len() || (i == 0 && o != 0) {
                return Err(self.error(format!("{what}: face offset {i} = {o} is not increasing within 0..={}", labels.len())));
            }
            last = o;
            out.push(o as usize);
        }
        let last = out.last().copied().unwrap_or(0);
        if out.is_empty() {
            out.push(0);
        }
        if last != labels.len() {
            return Err(self.error(format!("{what}: the last face offset {last} is not the label count {}", labels.len())));
        }
        Ok((out, labels))
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ListForm {
    Ascii,
    Uniform,
}

fn check_count(r: &FoamReader<'_>, n: Option<usize>, got: usize, what: &str) -> Result<()> {
    match n {
        Some(n) if n != got => Err(r.error(format!("{what}: the list says {n} elements but holds {got}"))),
        _ => Ok(()),
    }
}

fn parse_bits(s: &str) -> Option<usize> {
    match s.trim() {
        "32" => Some(4),
        "64" => Some(8),
        _ => None,
    }
}

fn decode_int(c: &[u8], big: bool) -> i64 {
    match (c.len(), big) {
        (4, false) => i32::from_le_bytes(c.try_into().unwrap()) as i64,
        (4, true) => i32::from_be_bytes(c.try_into().unwrap()) as i64,
        (8, false) => i64::from_le_bytes(c.try_into().unwrap()),
        _ => i64::from_be_bytes(c.try_into().unwrap()),
    }
}

fn decode_float(c: &[u8], big: bool) -> f64 {
    match (c.len(), big) {
        (4, false) => f32::from_le_bytes(c.try_into().unwrap()) as f64,
        (4, true) => f32::from_be_bytes(c.try_into().unwrap()) as f64,
        (8, false) => f64::from_le_bytes(c.try_into().unwrap()),
        _ => f64::from_be_bytes(c.try_into().unwrap()),
    }
}

/// A token as an error message shows it.
pub fn show(t: &Token<'_>) -> String {
    match t {
        Token::Punct(p) => format!("'{}'", *p as char),
        Token::Word(w) => format!("'{w}'"),
        Token::Str(s) => format!("\"{s}\""),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reader(text: &[u8]) -> FoamReader<'_> {
        FoamReader::new(Path::new("test"), text)
    }

    #[test]
    fn ascii_list_forms() {
        let mut r = reader(b"/* c */ 3(1 2 3) // x\n 4{7} 2\n(\n(1 2 3)\n(4 5 6e-1)\n) ((0 0 1)) 0() 3(0 1 2)");
        assert_eq!(r.read_label_list("a").unwrap(), vec![1, 2, 3]);
        assert_eq!(r.read_label_list("b").unwrap(), vec![7, 7, 7, 7]);
        assert_eq!(r.read_vector_list("c").unwrap(), vec![Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 0.6)]);
        assert_eq!(r.read_vector_list("d").unwrap(), vec![Vec3::new(0.0, 0.0, 1.0)]);
        assert!(r.read_label_list("e").unwrap().is_empty());
        assert_eq!(r.read_label_list("f").unwrap(), vec![0, 1, 2]);
    }

    #[test]
    fn binary_lists_and_header_arch() {
        let mut text = b"FoamFile { format binary; class labelList; arch \"LSB;label=32;scalar=64\"; }\n2\n(".to_vec();
        text.extend_from_slice(&5i32.to_le_bytes());
        text.extend_from_slice(&(-1i32).to_le_bytes());
        text.extend_from_slice(b")\n1(");
        for v in [1.5f64, -2.0, 3.25] {
            text.extend_from_slice(&v.to_le_bytes());
        }
        text.extend_from_slice(b")\n");
        let mut r = reader(&text);
        r.read_header().unwrap();
        assert!(r.header.binary && r.header.label_bytes == 4 && r.header.scalar_bytes == 8);
        assert_eq!(r.read_label_list("owner").unwrap(), vec![5, -1]);
        assert_eq!(r.read_vector_list("points").unwrap(), vec![Vec3::new(1.5, -2.0, 3.25)]);
    }

    #[test]
    fn errors_name_the_line_or_byte() {
        let mut r = reader(b"3\n(1 2\nx)");
        let e = r.read_label_list("owner").unwrap_err().to_string();
        assert!(e.contains("line 3") && e.contains("'x'"), "{e}");
        let mut r = reader(b"3(1 2)");
        assert!(r.read_label_list("owner").unwrap_err().to_string().contains("says 3 elements but holds 2"));
        let mut text = b"FoamFile { format binary; }\n3(".to_vec();
        text.extend_from_slice(&[0u8; 5]);
        let mut r = reader(&text);
        r.read_header().unwrap();
        let e = r.read_label_list("owner").unwrap_err().to_string();
        assert!(e.contains("byte") && e.contains("needs 12 bytes"), "{e}");
        assert!(e.contains("truncated") && e.contains("list of 3 entries ends after 1"), "{e}");
    }

    #[test]
    fn lists_cut_short_are_truncated() {
        let mut text = b"100\n(\n".to_vec();
        for i in 0..40 {
            text.extend_from_slice(format!("{i}\n").as_bytes());
        }
        let e = reader(&text).read_label_list("owner").unwrap_err().to_string();
        assert!(e.contains("truncated: owner: list of 100 entries ends after 40") && e.contains("line 43"), "{e}");
        let e = reader(b"3\n(\n(1 2 3)\n(4 5").read_vector_list("points").unwrap_err().to_string();
        assert!(e.contains("truncated: points: list of 3 entries ends after 1"), "{e}");
        let e = reader(b"2\n(\n3(0 1 2)\n4(0 1").read_face_list("faces").unwrap_err().to_string();
        assert!(e.contains("truncated: faces: list of 2 entries ends after 1"), "{e}");
        let e = reader(b"(1 2").read_label_list("owner").unwrap_err().to_string();
        assert!(e.contains("truncated: owner: the list ends after 2 entries without its ')'"), "{e}");
        let e = reader(b"FoamFile { format").read_header().unwrap_err().to_string();
        assert!(e.contains("truncated: the file ends at line 1"), "{e}");
        // Sizes beyond what a uniform list may expand to are refused before allocating.
        let e = reader(b"999999999{0}").read_label_list("owner").unwrap_err().to_string();
        assert!(e.contains("uniform list of 999999999 entries"), "{e}");
        // Binary data cut short before the closing ')'.
        let mut text = b"FoamFile { format binary; }\n1(".to_vec();
        text.extend_from_slice(&7i32.to_le_bytes());
        let mut r = reader(&text);
        r.read_header().unwrap();
        let e = r.read_label_list("owner").unwrap_err().to_string();
        assert!(e.contains("truncated") && e.contains("without the list's ')'"), "{e}");
    }
}
