//! CSV point clouds of velocity: one point per row with its position and velocity.
//!
//! Separators: commas, or else runs of spaces and tabs. Blank lines are skipped. The header is
//! the last non-numeric line before the first row of numbers (a leading `#` is dropped, so
//! OpenFOAM's raw `# x y z U_x U_y U_z` works). Header names are matched ignoring case, quotes,
//! spaces and a trailing unit in brackets (`x [m]`); accepted names per column:
//!
//! | column | names |
//! |---|---|
//! | x | `x`, `x-coordinate`, `points:0`, `points_0`, `coordinatex`, `coordinate_x` |
//! | u | `u`, `ux`, `u_x`, `u:0`, `u_0`, `u0`, `x-velocity`, `velocity:0`, `velocity_0`, `velocityx`, `velocity_x`, `vx` |
//!
//! and likewise for y/v (`…:1`, `…_1`, `y-…`) and z/w (`…:2`, `…_2`, `z-…`). This covers plain
//! `x,y,z,u,v,w`, OpenFOAM sets (`x,y,z,U_0,U_1,U_2`), Fluent exports (`nodenumber,
//! x-coordinate, …, x-velocity, …`, also with `cellnumber`) and ParaView (`Points:0`, `U:0`).
//! Other columns are ignored.
//!
//! Every row must give finite numbers for the six columns. A NaN (ParaView writes them for
//! invalid points, e.g. probes outside the mesh) or an infinity is an error naming its line and
//! column, like any other unreadable number: dropping such rows silently would turn the holes
//! they leave into free stream without a word. Filter them out before exporting (ParaView's
//! `Threshold` or `Clip`) when the rest of the file is wanted. A last line cut short (no newline
//! at the end of the file, too few fields or a broken number) is reported as truncated.

use crate::dataset::{Dataset, Loaded, SourceInfo};
use crate::error::{ImportError, Location, Result};
use std::path::Path;
use towline_core::Vec3;

const COLUMNS: [&str; 6] = ["x", "y", "z", "u", "v", "w"];

/// The accepted (normalised) header names for column `k` of x, y, z, u, v, w.
pub fn accepted_names(k: usize) -> Vec<String> {
    let axis = ["x", "y", "z"][k % 3];
    let i = k % 3;
    if k < 3 {
        vec![
            axis.into(),
            format!("{axis}-coordinate"),
            format!("points:{i}"),
            format!("points_{i}"),
            format!("coordinate{axis}"),
            format!("coordinate_{axis}"),
        ]
    } else {
        let letter = COLUMNS[k];
        vec![
            letter.into(),
            format!("u{axis}"),
            format!("u_{axis}"),
            format!("u:{i}"),
            format!("u_{i}"),
            format!("u{i}"),
            format!("{axis}-velocity"),
            format!("velocity:{i}"),
            format!("velocity_{i}"),
            format!("velocity{axis}"),
            format!("velocity_{axis}"),
            format!("v{axis}"),
        ]
    }
}

/// A header name as matched: lower case, without quotes, spaces or a trailing `[unit]`/`(unit)`.
fn normalise(name: &str) -> String {
    let mut s: String = name.chars().filter(|c| !c.is_whitespace() && *c != '"' && *c != '\'').collect::<String>().to_ascii_lowercase();
    for open in ['[', '('] {
        if let Some(i) = s.find(open) {
            if i > 0 {
                s.truncate(i);
            }
        }
    }
    s
}

fn split(line: &str) -> Vec<&str> {
    if line.contains(',') {
        let mut f: Vec<&str> = line.split(',').map(str::trim).collect();
        while f.last() == Some(&"") {
            f.pop();
        }
        f
    } else {
        line.split_whitespace().collect()
    }
}

fn numeric(fields: &[&str]) -> bool {
    !fields.is_empty() && fields.iter().all(|f| f.parse::<f64>().is_ok())
}

/// Finds the six columns in a header; the name of the first missing one otherwise.
fn columns(fields: &[&str]) -> std::result::Result<[usize; 6], usize> {
    let names: Vec<String> = fields.iter().map(|f| normalise(f)).collect();
    let mut out = [0usize; 6];
    for (k, o) in out.iter_mut().enumerate() {
        let acc = accepted_names(k);
        *o = names.iter().position(|n| acc.contains(n)).ok_or(k)?;
    }
    Ok(out)
}

/// Reads a CSV point cloud.
pub fn read_csv(path: &Path) -> Result<Loaded> {
    let text = std::fs::read_to_string(path).map_err(|e| ImportError::io(path, e))?;
    parse_csv(path, &text)
}

/// Parses CSV text (`path` names it in errors).
pub fn parse_csv(path: &Path, text: &str) -> Result<Loaded> {
    let mut header: Option<(usize, String, [usize; 6])> = None;
    let mut last_candidate: Option<(usize, String, usize)> = None;
    let mut points = Vec::new();
    let mut values = Vec::new();
    // A last line without its newline may be where the file was cut off.
    let cut_line = if text.is_empty() || text.ends_with('\n') { None } else { Some(text.lines().count()) };
    let bad_row = |line: usize, message: String| {
        if Some(line) == cut_line {
            ImportError::truncated(path, Location::Line(line), format!("the file ends in line {line}, which has no newline: {message}"))
        } else {
            ImportError::parse(path, Location::Line(line), message)
        }
    };
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let trimmed = raw.trim();
        if trimmed.is_empty() {
            continue;
        }
        let body = trimmed.strip_prefix('#').unwrap_or(trimmed).trim();
        let fields = split(body);
        let Some((_, _, cols)) = &header else {
            if !trimmed.starts_with('#') && numeric(&fields) {
                return Err(match last_candidate {
                    Some((l, h, k)) => ImportError::MissingColumn {
                        path: path.into(),
                        line: l,
                        column: COLUMNS[k],
                        accepted: accepted_names(k).join(", "),
                        header: h,
                    },
                    None => ImportError::parse(
                        path,
                        Location::Line(line),
                        "no header line before the numbers; start the file with a header such as x,y,z,u,v,w",
                    ),
                });
            }
            match columns(&fields) {
                Ok(c) => header = Some((line, body.to_string(), c)),
                Err(k) => last_candidate = Some((line, body.to_string(), k)),
            }
            continue;
        };
        if trimmed.starts_with('#') {
            continue;
        }
        let mut v = [0.0f64; 6];
        for (k, &c) in cols.iter().enumerate() {
            let f = fields
                .get(c)
                .ok_or_else(|| bad_row(line, format!("{} fields, but column '{}' is field {}", fields.len(), COLUMNS[k], c + 1)))?;
            let x: f64 =
                f.parse().map_err(|_| bad_row(line, format!("column '{}' (field {}): '{f}' is not a number", COLUMNS[k], c + 1)))?;
            if x.is_nan() {
                return Err(ImportError::parse(
                    path,
                    Location::Line(line),
                    format!(
                        "column '{}' (field {}) is NaN: rows with NaN values (invalid points) are not data; \
                         remove them from the file",
                        COLUMNS[k],
                        c + 1
                    ),
                ));
            }
            if x.is_infinite() {
                return Err(ImportError::parse(
                    path,
                    Location::Line(line),
                    format!("column '{}' (field {}) is infinite", COLUMNS[k], c + 1),
                ));
            }
            v[k] = x;
        }
        points.push(Vec3::new(v[0], v[1], v[2]));
        values.push(Vec3::new(v[3], v[4], v[5]));
    }
    if header.is_none() {
        return Err(match last_candidate {
            Some((l, h, k)) => ImportError::MissingColumn {
                path: path.into(),
                line: l,
                column: COLUMNS[k],
                accepted: accepted_names(k).join(", "),
                header: h,
            },
            None => ImportError::parse(path, Location::File, "the file is empty"),
        });
    }
    if points.is_empty() {
        return Err(ImportError::invalid(path, "the header is followed by no data rows"));
    }
    Ok(Loaded {
        dataset: Dataset::Cloud { points, values },
        info: SourceInfo { path: path.into(), format: "CSV point cloud".into(), field: "u,v,w".into(), time: None },
        pressure: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Loaded> {
        parse_csv(Path::new("cloud.csv"), text)
    }

    fn first(l: &Loaded) -> (Vec3, Vec3) {
        match &l.dataset {
            Dataset::Cloud { points, values } => (points[0], values[0]),
            _ => unreachable!(),
        }
    }

    #[test]
    fn header_variants_are_recognised() {
        let want = (Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.0));
        for text in [
            "x,y,z,u,v,w\n1,2,3,4,5,6\n",
            "x,y,z,U_0,U_1,U_2\n1,2,3,4,5,6\n",
            "nodenumber, x-coordinate, y-coordinate, z-coordinate, x-velocity, y-velocity, z-velocity\n  7, 1, 2, 3, 4, 5, 6\n",
            "cellnumber x-coordinate y-coordinate z-coordinate x-velocity y-velocity z-velocity\n 7 1 2 3 4 5 6\n",
            " X\tY\tZ\tU\tV\tW \n1\t2\t3\t4\t5\t6\n",
            "\"U:0\",\"U:1\",\"U:2\",\"Points:0\",\"Points:1\",\"Points:2\"\n4,5,6,1,2,3\n",
            "# U  POINT_DATA 1\n# x  y  z  U_x  U_y  U_z\n1 2 3 4 5 6\n",
            "x [m], y [m], z [m], u [m/s], v [m/s], w [m/s]\n1,2,3,4,5,6\n",
        ] {
            assert_eq!(first(&parse(text).unwrap()), want, "{text}");
        }
    }

    #[test]
    fn errors_name_the_missing_column_and_bad_numbers() {
        let e = parse("x,y,z,u,v\n1,2,3,4,5\n").unwrap_err().to_string();
        assert!(e.contains("cloud.csv") && e.contains("'w'") && e.contains("line 1"), "{e}");
        let e = parse("x,y,z,u,v,w\n1,2,3,4,5,six\n").unwrap_err().to_string();
        assert!(e.contains("line 2") && e.contains("'six'"), "{e}");
        let e = parse("1,2,3,4,5,6\n").unwrap_err().to_string();
        assert!(e.contains("no header"), "{e}");
        assert!(parse("x,y,z,u,v,w\n").is_err());
        assert!(parse("x,y,z,u,v,w\n1,2,3\n").unwrap_err().to_string().contains("line 2"));
    }

    #[test]
    fn nan_rows_are_errors_naming_line_and_column() {
        // Once skipped and counted; now an error at the first NaN.
        let e = parse("x,y,z,u,v,w\n1,2,3,4,5,6\nnan,0,0,1,1,1\n").unwrap_err().to_string();
        assert!(e.contains("cloud.csv") && e.contains("line 3") && e.contains("column 'x' (field 1) is NaN"), "{e}");
        let e = parse("x,y,z,u,v,w\n0,0,0,1,NaN,1\n1,1,1,nan,nan,nan\n").unwrap_err().to_string();
        assert!(e.contains("line 2") && e.contains("column 'v' (field 5) is NaN"), "{e}");
        let e = parse("x,y,z,u,v,w\n0,0,0,1,inf,1\n").unwrap_err().to_string();
        assert!(e.contains("line 2") && e.contains("column 'v' (field 5) is infinite"), "{e}");
    }

    #[test]
    fn a_last_line_cut_short_is_truncated() {
        let e = parse("x,y,z,u,v,w\n1,2,3,4,5,6\n1,2,3,4").unwrap_err().to_string();
        assert!(e.contains("line 3") && e.contains("truncated") && e.contains("column 'v' is field 5"), "{e}");
        let e = parse("x,y,z,u,v,w\n1,2,3,4,5,6\n1,2,3,4,5,6e").unwrap_err().to_string();
        assert!(e.contains("line 3") && e.contains("truncated") && e.contains("'6e'"), "{e}");
        // The same short row followed by a newline is a short row, not a truncation.
        let e = parse("x,y,z,u,v,w\n1,2,3,4\n").unwrap_err().to_string();
        assert!(e.contains("line 2") && !e.contains("truncated"), "{e}");
    }
}
