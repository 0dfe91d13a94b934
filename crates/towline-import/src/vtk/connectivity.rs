//! Cell connectivity of VTK files, checked entry by entry before it becomes a mesh: every point
//! index must be an integer naming one of the file's points, and a `VTK_POLYHEDRON` face stream
//! (`nFaces, n0, p.., n1, p.., ...`) must be as long as its counts say. The readers turn a
//! [`BadEntry`] into an error at the line, byte or array entry where the value is written, with
//! the value as written (a `-1` stays `-1`).

/// A cell entry that is not what it should be.
#[derive(Debug, Clone, PartialEq)]
pub struct BadEntry {
    /// The entry's position among the cell's entries (0-based).
    pub entry: usize,
    /// What is wrong, naming the cell.
    pub message: String,
}

/// The valid range of `n` point indices, for messages.
pub fn point_range(n: usize) -> String {
    match n {
        0 => "no index is valid".into(),
        n => format!("valid indices are 0..={}", n - 1),
    }
}

/// Checks one point index.
fn point(cell: &str, entry: usize, v: f64, n_points: usize) -> Result<u32, BadEntry> {
    let bad = |what: String| BadEntry { entry, message: format!("{cell}: {what}") };
    if v.fract() != 0.0 || !v.is_finite() {
        return Err(bad(format!("point index {v} is not an integer")));
    }
    if v < 0.0 || v >= n_points as f64 {
        return Err(bad(format!("point index {v} is out of range: there are {n_points} points ({})", point_range(n_points))));
    }
    Ok(v as u32)
}

/// Checks a count within a polyhedron stream.
fn count(cell: &str, entry: usize, v: f64, what: &str, left: usize) -> Result<usize, BadEntry> {
    if v.fract() != 0.0 || v < 0.0 || v > left as f64 {
        return Err(BadEntry {
            entry,
            message: format!("{cell}: polyhedron {what} {v} is not a count that fits the {left} entries left in the cell"),
        });
    }
    Ok(v as usize)
}

/// Appends the entries of one cell to `out` as point indices plus `shift` (the cell's piece's
/// first point among all pieces). `entries` are the cell's points, or for a polyhedron its face
/// stream (whose counts are copied as they are). `cell` names the cell in messages (`"cell 4"`,
/// `"piece 1, cell 4"`); `n_points` is the number of points the indices may refer to.
pub fn push_cell(out: &mut Vec<u32>, cell: &str, entries: &[f64], polyhedron: bool, n_points: usize, shift: usize) -> Result<(), BadEntry> {
    let shifted = |i: usize, p: u32| {
        u32::try_from(p as usize + shift)
            .ok()
            .filter(|&v| v != u32::MAX)
            .ok_or_else(|| BadEntry { entry: i, message: format!("{cell}: point {} is beyond 2³² − 1 points", p as usize + shift) })
    };
    if !polyhedron {
        for (i, &v) in entries.iter().enumerate() {
            let p = point(cell, i, v, n_points)?;
            out.push(shifted(i, p)?);
        }
        return Ok(());
    }
    let Some(&nf) = entries.first() else {
        return Err(BadEntry { entry: 0, message: format!("{cell}: empty polyhedron face stream") });
    };
    let nf = count(cell, 0, nf, "face count", entries.len() - 1)?;
    out.push(nf as u32);
    let mut at = 1;
    for face in 0..nf {
        let Some(&k) = entries.get(at) else {
            return Err(BadEntry {
                entry: at,
                message: format!("{cell}: the polyhedron face stream ends at face {face} of {nf} ({} entries)", entries.len()),
            });
        };
        let k = count(cell, at, k, &format!("face {face} size"), entries.len() - at - 1)?;
        out.push(k as u32);
        for i in at + 1..at + 1 + k {
            let p = point(cell, i, entries[i], n_points)?;
            out.push(shifted(i, p)?);
        }
        at += 1 + k;
    }
    if at != entries.len() {
        return Err(BadEntry {
            entry: at,
            message: format!("{cell}: polyhedron face stream has {} entries, its {nf} faces use {at}", entries.len()),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_indices_and_face_streams_are_checked_entry_by_entry() {
        let mut out = Vec::new();
        push_cell(&mut out, "cell 0", &[0.0, 1.0, 2.0, 3.0], false, 4, 10).unwrap();
        assert_eq!(out, vec![10, 11, 12, 13]);
        let e = push_cell(&mut out, "cell 3", &[0.0, -1.0, 2.0], false, 4, 0).unwrap_err();
        assert_eq!(e.entry, 1);
        assert!(
            e.message.contains("cell 3: point index -1 is out of range: there are 4 points (valid indices are 0..=3)"),
            "{}",
            e.message
        );
        let e = push_cell(&mut out, "cell 3", &[0.0, 4.0], false, 4, 0).unwrap_err();
        assert!(e.message.contains("point index 4 is out of range"), "{}", e.message);
        let e = push_cell(&mut out, "cell 3", &[0.5], false, 4, 0).unwrap_err();
        assert!(e.message.contains("0.5 is not an integer"), "{}", e.message);
        // A tetrahedron as a polyhedron stream; then one whose second face runs past the cell.
        out.clear();
        let tet = [4.0, 3.0, 0.0, 2.0, 1.0, 3.0, 0.0, 1.0, 3.0, 3.0, 1.0, 2.0, 3.0, 3.0, 2.0, 0.0, 3.0];
        push_cell(&mut out, "cell 0", &tet, true, 4, 0).unwrap();
        assert_eq!(out.len(), tet.len());
        let e = push_cell(&mut out, "cell 1", &[2.0, 3.0, 0.0, 1.0, 2.0, 9.0, 0.0], true, 4, 0).unwrap_err();
        assert_eq!(e.entry, 5);
        assert!(e.message.contains("face 1 size 9"), "{}", e.message);
    }
}
