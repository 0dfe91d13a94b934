//! `cable.pvd` with one VTK XML PolyData (`.vtp`) polyline per output time, for ParaView, in
//! frame E; `cable_body.pvd` with the same frames in the vehicle's body frame, where the vehicle
//! stands still and `vehicle.vtp` (its surface) shows it.
//!
//! A small writer rather than a crate: the files are a few dozen lines of XML with the arrays
//! appended as raw binary, and ParaView reads them as an animation through the `.pvd` collection.

use super::Frame;
use std::fmt::Write;

/// The frame a cable series is written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeriesFrame {
    /// Frame E (earth-fixed): `cable.pvd`, `cable/frame_*.vtp`, with `body_position` as an array.
    Earth,
    /// The body frame: `cable_body.pvd`, `cable_body/frame_*.vtp`, with `e_position` as an array.
    Body,
}

/// Returns `(relative path, contents)` for the `.pvd` and every `.vtp` file in frame E; the
/// `.vtp` files go in the folder `cable/`.
pub fn write_pvd_series(frames: &[Frame]) -> Vec<(String, Vec<u8>)> {
    write_pvd_series_in(frames, SeriesFrame::Earth)
}

/// [`write_pvd_series`] in the frame `in_frame` (docs/outputs.md).
pub fn write_pvd_series_in(frames: &[Frame], in_frame: SeriesFrame) -> Vec<(String, Vec<u8>)> {
    let (pvd_name, folder) = match in_frame {
        SeriesFrame::Earth => ("cable.pvd", "cable"),
        SeriesFrame::Body => ("cable_body.pvd", "cable_body"),
    };
    let mut files = Vec::with_capacity(frames.len() + 1);
    let mut pvd = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n",
    );
    for (k, frame) in frames.iter().enumerate() {
        let name = format!("{folder}/frame_{k:05}.vtp");
        let _ = writeln!(pvd, "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{name}\"/>", frame.time);
        files.push((name, polyline(frame, in_frame)));
    }
    pvd.push_str("  </Collection>\n</VTKFile>\n");
    files.insert(0, (pvd_name.to_string(), pvd.into_bytes()));
    files
}

/// The vehicle's surface, `mesh` (body frame, m), as VTK XML PolyData triangles, arrays appended
/// as raw binary: `vehicle.vtp`, which sits still under the cable of `cable_body.pvd`.
pub fn vehicle_vtp(mesh: &towline_vehicle::geometry::mesh::TriMesh) -> Vec<u8> {
    let (nv, nt) = (mesh.vertices.len(), mesh.triangles.len());
    let sizes = [4 + 8 * 3 * nv, 4 + 8 * 3 * nt, 4 + 8 * nt];
    let head = format!(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <PolyData>\n    <Piece NumberOfPoints=\"{nv}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"{nt}\">\n      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/>\n      </Points>\n      <Polys>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"{}\"/>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"{}\"/>\n      </Polys>\n    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _",
        sizes[0],
        sizes[0] + sizes[1]
    );
    let mut out = Vec::with_capacity(head.len() + sizes.iter().sum::<usize>() + 32);
    out.extend_from_slice(head.as_bytes());
    append_block(&mut out, &mut mesh.vertices.iter().flat_map(|v| [v.x, v.y, v.z]).map(f64::to_le_bytes), 3 * nv);
    append_block(&mut out, &mut mesh.triangles.iter().flatten().map(|&i| i64::from(i).to_le_bytes()), 3 * nt);
    append_block(&mut out, &mut (1..=nt as i64).map(|k| (3 * k).to_le_bytes()), nt);
    out.extend_from_slice(b"\n  </AppendedData>\n</VTKFile>\n");
    out
}

/// Appends one raw block of `count` 8-byte values: its UInt32 byte count, then the values.
fn append_block(out: &mut Vec<u8>, values: &mut dyn Iterator<Item = [u8; 8]>, count: usize) {
    out.extend_from_slice(&((8 * count) as u32).to_le_bytes());
    for v in values {
        out.extend_from_slice(&v);
    }
}

/// The arrays of one frame, in the order they are appended.
fn arrays(frame: &Frame, in_frame: SeriesFrame) -> [(&'static str, &'static str, usize); 6] {
    let n = frame.positions.len();
    let other = match in_frame {
        SeriesFrame::Earth => "body_position",
        SeriesFrame::Body => "e_position",
    };
    [
        ("Float64", "", 3 * n),
        ("Float64", "tension", n),
        ("Float64", "velocity", 3 * n),
        ("Float64", other, 3 * n),
        ("Int64", "connectivity", n),
        ("Int64", "offsets", 1),
    ]
}

/// One frame as VTK XML PolyData with its arrays appended as raw little-endian binary (each
/// block a UInt32 byte count and the values): no text formatting of numbers, a quarter of the
/// size of the ASCII form.
fn polyline(frame: &Frame, in_frame: SeriesFrame) -> Vec<u8> {
    let n = frame.positions.len();
    let mut offsets = [0usize; 6];
    let mut at = 0;
    for (k, (_, _, count)) in arrays(frame, in_frame).iter().enumerate() {
        offsets[k] = at;
        at += 4 + 8 * count;
    }
    let array = |k: usize, components: usize| {
        let (ty, name, _) = arrays(frame, in_frame)[k];
        let name = if name.is_empty() { String::new() } else { format!(" Name=\"{name}\"") };
        let comp = if components > 1 { format!(" NumberOfComponents=\"{components}\"") } else { String::new() };
        format!("<DataArray type=\"{ty}\"{name}{comp} format=\"appended\" offset=\"{}\"/>", offsets[k])
    };
    let head = format!(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <PolyData>\n    <Piece NumberOfPoints=\"{n}\" NumberOfVerts=\"0\" NumberOfLines=\"1\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n      <Points>\n        {}\n      </Points>\n      <PointData Scalars=\"tension\" Vectors=\"velocity\">\n        {}\n        {}\n        {}\n      </PointData>\n      <Lines>\n        {}\n        {}\n      </Lines>\n    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _",
        array(0, 3),
        array(1, 1),
        array(2, 3),
        array(3, 3),
        array(4, 1),
        array(5, 1)
    );
    let mut out = Vec::with_capacity(head.len() + at + 32);
    out.extend_from_slice(head.as_bytes());
    let vecs = |v: &[towline_core::Vec3]| v.iter().flat_map(|p| [p.x, p.y, p.z]).map(f64::to_le_bytes).collect::<Vec<_>>();
    let (points, other) = match in_frame {
        SeriesFrame::Earth => (&frame.positions, &frame.body_positions),
        SeriesFrame::Body => (&frame.body_positions, &frame.positions),
    };
    append_block(&mut out, &mut vecs(points).into_iter(), 3 * n);
    append_block(&mut out, &mut frame.tensions.iter().map(|t| t.to_le_bytes()), n);
    append_block(&mut out, &mut vecs(&frame.velocities).into_iter(), 3 * n);
    append_block(&mut out, &mut vecs(other).into_iter(), 3 * n);
    append_block(&mut out, &mut (0..n as i64).map(i64::to_le_bytes), n);
    append_block(&mut out, &mut std::iter::once((n as i64).to_le_bytes()), 1);
    out.extend_from_slice(b"\n  </AppendedData>\n</VTKFile>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use towline_core::Vec3;

    #[test]
    fn appended_blocks_sit_at_their_offsets_and_hold_the_frame() {
        let frame = Frame {
            time: 1.5,
            positions: vec![Vec3::new(0.0, 0.0, 0.0), Vec3::new(-0.1, 0.0, 0.01), Vec3::new(-0.2, 0.01, 0.02)],
            body_positions: vec![Vec3::new(1.0, 2.0, 3.0); 3],
            velocities: vec![Vec3::new(0.5, -0.5, 0.25); 3],
            tensions: vec![10.0, 9.5, 9.0],
        };
        let bytes = polyline(&frame, SeriesFrame::Earth);
        let marker = b"encoding=\"raw\">\n   _";
        let start = bytes.windows(marker.len()).position(|w| w == marker).unwrap() + marker.len();
        let text = String::from_utf8_lossy(&bytes[..start]);
        let offset = |name: &str| -> usize {
            let at = text.find(&format!("Name=\"{name}\"")).unwrap();
            let rest = &text[at..];
            let o = rest.find("offset=\"").unwrap() + 8;
            rest[o..o + rest[o..].find('"').unwrap()].parse().unwrap()
        };
        let read = |off: usize, k: usize| f64::from_le_bytes(bytes[start + off + 4 + 8 * k..start + off + 12 + 8 * k].try_into().unwrap());
        let count = |off: usize| u32::from_le_bytes(bytes[start + off..start + off + 4].try_into().unwrap());
        // Points first, at offset 0: node 2's z.
        assert_eq!(count(0), 72);
        assert_eq!(read(0, 8), 0.02);
        assert_eq!(read(offset("tension"), 1), 9.5);
        assert_eq!(read(offset("velocity"), 5), 0.25);
        assert_eq!(read(offset("body_position"), 4), 2.0);
        let conn = offset("connectivity");
        assert_eq!(i64::from_le_bytes(bytes[start + conn + 4 + 16..start + conn + 28].try_into().unwrap()), 2);
        assert!(bytes.ends_with(b"</AppendedData>\n</VTKFile>\n"));
        // In the body frame the two position sets trade places.
        let body = polyline(&frame, SeriesFrame::Body);
        let text = String::from_utf8_lossy(&body);
        assert!(text.contains("Name=\"e_position\"") && !text.contains("Name=\"body_position\""));
        let s0 = body.windows(marker.len()).position(|w| w == marker).unwrap() + marker.len();
        let at = |k: usize| f64::from_le_bytes(body[s0 + 4 + 8 * k..s0 + 12 + 8 * k].try_into().unwrap());
        assert_eq!((at(0), at(1), at(2)), (1.0, 2.0, 3.0));
    }
}
