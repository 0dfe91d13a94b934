//! Binary encodings of XML VTK `DataArray`s.
//!
//! A binary block is a header of `UInt32` or `UInt64` integers (`header_type`), in the file's
//! `byte_order`, followed by the data:
//! - uncompressed: `[nbytes]` then `nbytes` of data;
//! - `vtkZLibDataCompressor`: `[nblocks, blocksize, lastblocksize, csize_0 … csize_{n−1}]` then
//!   the zlib streams of each block (each inflating to `blocksize` bytes, the last to
//!   `lastblocksize` when non-zero).
//!
//! `format="binary"` (inline) and `encoding="base64"` (appended) blocks are base64 text. VTK
//! encodes the header and the data as two base64 streams; foamToVTK encodes them as one. Both are
//! read: a separately encoded header ends in `=` padding (4- and 8-byte integers are never a
//! multiple of 3 bytes), a joint one does not. `encoding="raw"` appended blocks are bytes.

use base64::Engine;
use flate2::read::ZlibDecoder;
use std::io::Read;

/// How a file's binary blocks are laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BlockLayout {
    /// `byte_order="BigEndian"`.
    pub big_endian: bool,
    /// `header_type="UInt64"` (else UInt32).
    pub header_u64: bool,
    /// `compressor="vtkZLibDataCompressor"`.
    pub zlib: bool,
}

impl BlockLayout {
    fn header_size(&self) -> usize {
        if self.header_u64 {
            8
        } else {
            4
        }
    }

    /// Header integer `i` of `head` (as a size: larger than any block of memory is an error).
    fn int(&self, head: &[u8], i: usize, what: &str) -> Result<usize, String> {
        let hs = self.header_size();
        let b = head.get(i * hs..(i + 1) * hs).ok_or_else(|| format!("{what}: the header ends before its integer {i}"))?;
        let mut a = [0u8; 8];
        let v = if self.big_endian {
            a[8 - hs..].copy_from_slice(b);
            u64::from_be_bytes(a)
        } else {
            a[..hs].copy_from_slice(b);
            u64::from_le_bytes(a)
        };
        usize::try_from(v)
            .ok()
            .filter(|&n| n <= MAX_BLOCK)
            .ok_or_else(|| format!("{what}: header value {v} is beyond the supported {MAX_BLOCK}"))
    }
}

/// The largest block or block count a header may give (bytes): a guard against sizes that
/// would overflow before the data prove them wrong.
const MAX_BLOCK: usize = 1 << 40;

fn b64(s: &[u8]) -> Result<Vec<u8>, String> {
    base64::engine::general_purpose::STANDARD.decode(s).map_err(|e| format!("invalid base64: {e}"))
}

fn chars_for(bytes: usize) -> usize {
    bytes.div_ceil(3) * 4
}

fn get<'a>(s: &'a [u8], n: usize, what: &str) -> Result<&'a [u8], String> {
    s.get(..n).ok_or_else(|| format!("{what}: the block ends after {} of {n} bytes", s.len()))
}

/// The size of a compressed block's header: `3 + nblocks` integers.
fn compressed_header_bytes(nb: usize, layout: &BlockLayout) -> usize {
    (3 + nb) * layout.header_size()
}

/// Decodes a base64 block starting at `s[0]` (whitespace removed); `s` may run past the block.
pub fn decode_base64_block(s: &[u8], layout: &BlockLayout) -> Result<Vec<u8>, String> {
    let hs = layout.header_size();
    if !layout.zlib {
        let hchars = chars_for(hs);
        let head = get(s, hchars, "base64 header")?;
        let n = layout.int(&b64(head)?, 0, "base64 header")?;
        return if head.contains(&b'=') {
            let data = b64(get(&s[hchars..], chars_for(n), "base64 data")?)?;
            Ok(get(&data, n, "base64 data")?.to_vec())
        } else {
            let all = b64(get(s, chars_for(hs + n), "base64 data")?)?;
            Ok(get(all.get(hs..).unwrap_or(&[]), n, "base64 data")?.to_vec())
        };
    }
    let first = b64(get(s, chars_for(3 * hs), "compressed header")?)?;
    let nb = layout.int(&first, 0, "compressed header")?;
    let hbytes = compressed_header_bytes(nb, layout);
    let hchars = chars_for(hbytes);
    let head_text = get(s, hchars, "compressed header")?;
    let head = b64(head_text)?;
    let total = compressed_total(&head, nb, layout)?;
    let data = if head_text.contains(&b'=') {
        b64(get(&s[hchars..], chars_for(total), "compressed data")?)?
    } else {
        let all = b64(get(s, chars_for(hbytes + total), "compressed data")?)?;
        all.get(hbytes..).unwrap_or(&[]).to_vec()
    };
    inflate(&head, nb, &data, layout)
}

/// The sum of a compressed header's block sizes.
fn compressed_total(head: &[u8], nb: usize, layout: &BlockLayout) -> Result<usize, String> {
    let mut total = 0usize;
    for i in 0..nb {
        total = total
            .checked_add(layout.int(head, 3 + i, "compressed header")?)
            .filter(|&t| t <= MAX_BLOCK)
            .ok_or_else(|| format!("compressed header: the {nb} block sizes add up beyond {MAX_BLOCK} bytes"))?;
    }
    Ok(total)
}

/// Decodes a raw (appended) block starting at `s[0]`.
pub fn decode_raw_block(s: &[u8], layout: &BlockLayout) -> Result<Vec<u8>, String> {
    let hs = layout.header_size();
    if !layout.zlib {
        let n = layout.int(get(s, hs, "raw header")?, 0, "raw header")?;
        return Ok(get(&s[hs..], n, "raw data")?.to_vec());
    }
    let nb = layout.int(get(s, hs, "compressed header")?, 0, "compressed header")?;
    let hbytes = compressed_header_bytes(nb, layout);
    let head = get(s, hbytes, "compressed header")?;
    let total = compressed_total(head, nb, layout)?;
    let data = get(&s[hbytes..], total, "compressed data")?;
    inflate(head, nb, data, layout)
}

/// Inflates the `nb` zlib blocks described by `head` from `data`. Each block is inflated to at
/// most the size its header gives (a longer one is an error), so memory follows the data.
fn inflate(head: &[u8], nb: usize, data: &[u8], layout: &BlockLayout) -> Result<Vec<u8>, String> {
    let bs = layout.int(head, 1, "compressed header")?;
    let last = layout.int(head, 2, "compressed header")?;
    let mut out = Vec::new();
    let mut at = 0usize;
    for i in 0..nb {
        let cs = layout.int(head, 3 + i, "compressed header")?;
        let chunk =
            at.checked_add(cs).and_then(|end| data.get(at..end)).ok_or_else(|| format!("compressed block {i} runs past the data"))?;
        at += cs;
        let want = if i + 1 == nb && last != 0 { last } else { bs };
        let before = out.len();
        ZlibDecoder::new(chunk).take(want as u64 + 1).read_to_end(&mut out).map_err(|e| format!("compressed block {i}: {e}"))?;
        if out.len() - before != want {
            let got = out.len() - before;
            let size = if got > want { format!("more than {want}") } else { got.to_string() };
            return Err(format!("compressed block {i} inflates to {size} bytes, the header says {want}"));
        }
    }
    Ok(out)
}

/// Size in bytes of an XML VTK data type.
pub fn type_size(ty: &str) -> Option<usize> {
    Some(match ty {
        "Int8" | "UInt8" | "Char" => 1,
        "Int16" | "UInt16" => 2,
        "Int32" | "UInt32" | "Float32" => 4,
        "Int64" | "UInt64" | "Float64" => 8,
        _ => return None,
    })
}

/// Converts raw bytes of type `ty` to numbers.
pub fn to_numbers(raw: &[u8], ty: &str, big_endian: bool) -> Result<Vec<f64>, String> {
    let size = type_size(ty).ok_or_else(|| format!("data type '{ty}' is not supported"))?;
    if !raw.chunks_exact(size).remainder().is_empty() {
        return Err(format!("{} bytes are not a whole number of {ty} values", raw.len()));
    }
    macro_rules! conv {
        ($t:ty, $c:expr) => {{
            let a: [u8; std::mem::size_of::<$t>()] = $c.try_into().unwrap();
            (if big_endian { <$t>::from_be_bytes(a) } else { <$t>::from_le_bytes(a) }) as f64
        }};
    }
    Ok(raw
        .chunks_exact(size)
        .map(|c| match ty {
            "Int8" | "Char" => c[0] as i8 as f64,
            "UInt8" => c[0] as f64,
            "Int16" => conv!(i16, c),
            "UInt16" => conv!(u16, c),
            "Int32" => conv!(i32, c),
            "UInt32" => conv!(u32, c),
            "Int64" => conv!(i64, c),
            "UInt64" => conv!(u64, c),
            "Float32" => conv!(f32, c),
            _ => conv!(f64, c),
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use flate2::write::ZlibEncoder;
    use std::io::Write;

    fn enc(b: &[u8]) -> Vec<u8> {
        base64::engine::general_purpose::STANDARD.encode(b).into_bytes()
    }

    #[test]
    fn separate_and_joint_base64_and_zlib_blocks_decode() {
        let data: Vec<u8> = (0..=40u8).collect();
        for header_u64 in [false, true] {
            let layout = BlockLayout { big_endian: false, header_u64, zlib: false };
            let head: Vec<u8> =
                if header_u64 { (data.len() as u64).to_le_bytes().to_vec() } else { (data.len() as u32).to_le_bytes().to_vec() };
            let mut separate = enc(&head);
            separate.extend(enc(&data));
            separate.extend_from_slice(b"trailing");
            assert_eq!(decode_base64_block(&separate, &layout).unwrap(), data);
            let joint = enc(&[head.clone(), data.clone()].concat());
            assert_eq!(decode_base64_block(&joint, &layout).unwrap(), data);
            let raw = [head, data.clone(), b"xx".to_vec()].concat();
            assert_eq!(decode_raw_block(&raw, &layout).unwrap(), data);
        }
        // zlib, two blocks of 32 and 9 bytes, UInt32 header.
        let layout = BlockLayout { big_endian: false, header_u64: false, zlib: true };
        let mut comp = Vec::new();
        let mut sizes = Vec::new();
        for chunk in data.chunks(32) {
            let mut e = ZlibEncoder::new(Vec::new(), flate2::Compression::default());
            e.write_all(chunk).unwrap();
            let c = e.finish().unwrap();
            sizes.push(c.len() as u32);
            comp.extend(c);
        }
        let mut head = vec![2u32, 32, 9];
        head.extend(sizes);
        let head: Vec<u8> = head.iter().flat_map(|v| v.to_le_bytes()).collect();
        let mut text = enc(&head);
        text.extend(enc(&comp));
        assert_eq!(decode_base64_block(&text, &layout).unwrap(), data);
        assert_eq!(decode_raw_block(&[head, comp].concat(), &layout).unwrap(), data);
        assert!(decode_raw_block(&[1, 0, 0], &layout).is_err());
        assert_eq!(to_numbers(&1.5f32.to_be_bytes(), "Float32", true).unwrap(), vec![1.5]);
    }
}
