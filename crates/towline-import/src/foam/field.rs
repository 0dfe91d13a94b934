//! A `volVectorField` file (e.g. `292/U`, or the `C` that `postProcess -func writeCellCentres`
//! writes): its `internalField`, either `uniform (x y z)` or `nonuniform List<vector>` in any
//! list form (ASCII, binary, `N{...}`), and (with [`read_vector_field_file`]) its
//! `boundaryField`: each patch entry's `type` and `value`, which the cellPoint interpolation
//! needs at boundary points (see [`super::boundary`]). And a `volScalarField`'s internal field
//! ([`read_scalar_field`], for the kinematic pressure `p`).

use super::lexer::{show, FoamReader, Token};
use super::polymesh::read_bytes;
use crate::error::{ImportError, Location, Result};
use std::path::Path;
use towline_core::Vec3;

/// An internal field as stored: vectors (`U`) by default, or scalars ([`ScalarField`]).
#[derive(Debug, Clone, PartialEq)]
pub enum InternalField<T = Vec3> {
    /// `uniform value`: one value for every cell.
    Uniform(T),
    /// One value per cell.
    Values(Vec<T>),
}

/// A scalar internal field as stored (`p`).
pub type ScalarField = InternalField<f64>;

impl<T: Clone> InternalField<T> {
    /// The per-cell values of a mesh with `n_cells` cells; `path` names the file in the error.
    pub fn expand(self, n_cells: usize, path: &Path) -> Result<Vec<T>> {
        match self {
            InternalField::Uniform(v) => Ok(vec![v; n_cells]),
            InternalField::Values(v) if v.len() == n_cells => Ok(v),
            InternalField::Values(v) => {
                Err(ImportError::invalid(path, format!("internalField has {} values but the mesh has {n_cells} cells", v.len())))
            }
        }
    }
}

/// Reads the internal field of the volScalarField file `path` (e.g. `292/p`); its
/// `boundaryField` is not read.
pub fn read_scalar_field(path: &Path) -> Result<ScalarField> {
    Ok(read_file(path, &SCALAR, false)?.0)
}

/// How one kind of field is read: its `FoamFile` class, its `nonuniform` list type, and the
/// readers of one value (`uniform`) and of a list.
struct ValueKind<T> {
    class: &'static str,
    list: &'static str,
    one: for<'a> fn(&mut FoamReader<'a>, &str) -> Result<T>,
    many: for<'a> fn(&mut FoamReader<'a>, &str) -> Result<Vec<T>>,
}

const VECTOR: ValueKind<Vec3> = ValueKind {
    class: "volVectorField",
    list: "List<vector>",
    one: |r, what| r.read_vector(what),
    many: |r, what| r.read_vector_list(what),
};
const SCALAR: ValueKind<f64> = ValueKind {
    class: "volScalarField",
    list: "List<scalar>",
    one: |r, what| r.read_scalar(what),
    many: |r, what| r.read_scalar_list(what),
};

/// One entry of a field's `boundaryField`.
#[derive(Debug, Clone, PartialEq)]
pub struct PatchField {
    /// The key: a patch name, a patch group, or (when `pattern`) a regular expression.
    pub key: String,
    /// Whether the key was quoted, which makes it a regular expression in OpenFOAM.
    pub pattern: bool,
    /// The `type` entry (`noSlip`, `fixedValue`, `freestreamVelocity`, ...); empty if missing.
    pub kind: String,
    /// The `value` entry, when there is one in a readable form (`uniform (x y z)` or
    /// `nonuniform List<vector>`).
    pub value: Option<InternalField>,
}

/// A volVectorField file's internal field and boundary entries.
#[derive(Debug, Clone, PartialEq)]
pub struct VectorFieldFile {
    /// The cell values.
    pub internal: InternalField,
    /// The `boundaryField` entries, in file order (empty when the file has none).
    pub boundary: Vec<PatchField>,
}

/// Reads the internal field of the volVectorField file `path`.
pub fn read_vector_field(path: &Path) -> Result<InternalField> {
    Ok(read_field(path, false)?.internal)
}

/// Reads the internal field and the `boundaryField` entries of the volVectorField file `path`.
pub fn read_vector_field_file(path: &Path) -> Result<VectorFieldFile> {
    read_field(path, true)
}

fn read_field(path: &Path, with_boundary: bool) -> Result<VectorFieldFile> {
    let (internal, boundary) = read_file(path, &VECTOR, with_boundary)?;
    Ok(VectorFieldFile { internal, boundary })
}

/// A field file of `kind`: its internal field and (with `with_boundary`) its `boundaryField`
/// entries.
fn read_file<T>(path: &Path, kind: &ValueKind<T>, with_boundary: bool) -> Result<(InternalField<T>, Vec<PatchField>)> {
    let bytes = read_bytes(path)?;
    let mut r = FoamReader::new(path, &bytes);
    r.read_header()?;
    let class = r.header.class().to_string();
    if !class.is_empty() && class != kind.class {
        return Err(ImportError::parse(path, Location::Key("FoamFile.class".into()), format!("'{class}' is not a {}", kind.class)));
    }
    let mut internal = None;
    let mut boundary = Vec::new();
    loop {
        let key = match r.next_token()? {
            None => break,
            Some(Token::Word(w)) => w,
            Some(t) => return Err(r.error(format!("expected a dictionary key, found {}", show(&t)))),
        };
        if key.starts_with('#') {
            r.skip_line();
            continue;
        }
        if key == "boundaryField" && with_boundary {
            boundary = read_boundary_field(&mut r)?;
            if internal.is_some() {
                break;
            }
            continue;
        }
        if key != "internalField" {
            r.skip_entry()?;
            continue;
        }
        let field = match r.expect_word("'uniform' or 'nonuniform'")? {
            "uniform" => InternalField::Uniform((kind.one)(&mut r, "internalField")?),
            "nonuniform" => {
                let ty = r.expect_word("the list type")?;
                if ty != kind.list {
                    return Err(r.error(format!("internalField is a '{ty}', expected {}", kind.list)));
                }
                InternalField::Values((kind.many)(&mut r, "internalField")?)
            }
            other => return Err(r.error(format!("internalField must be 'uniform' or 'nonuniform', found '{other}'"))),
        };
        r.expect_punct(b';', "after internalField")?;
        internal = Some(field);
        if !with_boundary || !boundary.is_empty() {
            break;
        }
    }
    let internal = internal.ok_or_else(|| ImportError::parse(path, Location::Key("internalField".into()), "missing"))?;
    Ok((internal, boundary))
}

/// Reads `{ name { type …; value …; … } … }` after the `boundaryField` keyword.
fn read_boundary_field(r: &mut FoamReader<'_>) -> Result<Vec<PatchField>> {
    r.expect_punct(b'{', "opening boundaryField")?;
    let mut out = Vec::new();
    loop {
        let (key, pattern) = match r.expect_token("a patch entry or '}' in boundaryField")? {
            Token::Punct(b'}') => return Ok(out),
            Token::Word(w) if w.starts_with('#') => {
                // #includeEtc "caseDicts/setConstraintTypes" and the like: constraint patches are
                // known from the mesh's boundary file anyway.
                r.skip_line();
                continue;
            }
            Token::Word(w) => (w.to_string(), false),
            Token::Str(s) => (s.to_string(), true),
            t => return Err(r.error(format!("expected a patch name in boundaryField, found {}", show(&t)))),
        };
        match r.expect_token(&format!("the entry of patch '{key}'"))? {
            Token::Punct(b'{') => {}
            _ => {
                // `name $macro;` or similar: not a patch dictionary we can read.
                skip_to_semicolon(r)?;
                continue;
            }
        }
        let mut entry = PatchField { key: key.clone(), pattern, kind: String::new(), value: None };
        loop {
            let k = match r.expect_token(&format!("an entry of patch '{key}' or '}}'"))? {
                Token::Punct(b'}') => break,
                Token::Word(w) => w,
                Token::Str(_) => {
                    r.skip_entry()?;
                    continue;
                }
                t => return Err(r.error(format!("expected an entry of patch '{key}', found {}", show(&t)))),
            };
            if k.starts_with('#') {
                r.skip_line();
                continue;
            }
            match k {
                "type" => {
                    entry.kind = r.expect_word(&format!("the type of patch '{key}'"))?.to_string();
                    r.expect_punct(b';', &format!("after {key}.type"))?;
                }
                "value" => {
                    let save = r.position();
                    match r.expect_token(&format!("{key}.value"))? {
                        Token::Word("uniform") => {
                            let save2 = r.position();
                            if let Some(Token::Punct(b'(')) = r.next_token()? {
                                r.set_position(save2);
                                entry.value = Some(InternalField::Uniform(r.read_vector(&format!("{key}.value"))?));
                                r.expect_punct(b';', &format!("after {key}.value"))?;
                            } else {
                                skip_to_semicolon(r)?;
                            }
                        }
                        Token::Word("nonuniform") => {
                            let ty = r.expect_word(&format!("the list type of {key}.value"))?;
                            if ty == "List<vector>" {
                                entry.value = Some(InternalField::Values(r.read_vector_list(&format!("{key}.value"))?));
                                r.expect_punct(b';', &format!("after {key}.value"))?;
                            } else if ty.starts_with("List<") {
                                r.skip_typed_list(ty)?;
                                skip_to_semicolon(r)?;
                            } else {
                                // `nonuniform 0()`: an empty list without a type.
                                r.set_position(save);
                                r.skip_entry()?;
                            }
                        }
                        _ => {
                            r.set_position(save);
                            r.skip_entry()?;
                        }
                    }
                }
                _ => r.skip_entry()?,
            }
        }
        out.push(entry);
    }
}

/// Skips tokens up to and including the next `;` at this level.
fn skip_to_semicolon(r: &mut FoamReader<'_>) -> Result<()> {
    let mut depth = 0i32;
    loop {
        match r.expect_token("';'")? {
            Token::Punct(b';') if depth == 0 => return Ok(()),
            Token::Punct(b'(') | Token::Punct(b'{') | Token::Punct(b'[') => depth += 1,
            Token::Punct(b')') | Token::Punct(b'}') | Token::Punct(b']') => depth -= 1,
            _ => {}
        }
    }
}
