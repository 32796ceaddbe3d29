//! STL output, binary and ASCII. Facet normals are the unit right-hand normals of the
//! triangles (zeros for a zero-area triangle).

use std::fmt::Write as _;

use super::Mesh;

/// A header line without line breaks or non-ASCII characters (STL readers choke on them).
fn clean_name(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_graphic() || c == ' ' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.trim().is_empty() {
        "hull".to_string()
    } else {
        s
    }
}

/// Appends binary STL to `w`: an 80-byte header naming the hull, the triangle count, then
/// per triangle the normal and three vertices as little-endian f32 and a zero attribute
/// word. STL counts triangles in a u32; a larger mesh is written with its first u32::MAX
/// triangles, which no loft reaches ([`super::MAX_VERTICES`]).
pub fn write_binary(w: &mut Vec<u8>, mesh: &Mesh, name: &str) {
    let mut header = [b' '; 80];
    let text = format!("hullfit mesh: {}", clean_name(name));
    // "solid" at the start would make some readers take the file for ASCII.
    let bytes = text.as_bytes();
    let n = bytes.len().min(80);
    header[..n].copy_from_slice(&bytes[..n]);
    w.extend_from_slice(&header);
    let count = u32::try_from(mesh.triangles.len()).unwrap_or(u32::MAX);
    w.reserve(50 * count as usize);
    w.extend_from_slice(&count.to_le_bytes());
    let mut rec = [0u8; 50];
    for (i, t) in mesh.triangles.iter().enumerate().take(count as usize) {
        let normal = mesh.normal(i);
        let mut put = |k: usize, v: [f64; 3]| {
            for (j, c) in v.iter().enumerate() {
                let o = 12 * k + 4 * j;
                rec[o..o + 4].copy_from_slice(&(*c as f32).to_le_bytes());
            }
        };
        put(0, normal);
        for (k, &v) in t.iter().enumerate() {
            put(k + 1, mesh.vertices[v as usize]);
        }
        w.extend_from_slice(&rec);
    }
}

/// Appends ASCII STL to `out`: `solid <name>` … `endsolid <name>`, coordinates in full f64
/// precision (shortest round trip).
pub fn write_ascii(out: &mut Vec<u8>, mesh: &Mesh, name: &str) {
    let name = clean_name(name).replace(' ', "_");
    let mut w = String::with_capacity(250 * mesh.triangles.len() + 64);
    let _ = writeln!(w, "solid {name}");
    for (i, t) in mesh.triangles.iter().enumerate() {
        let n = mesh.normal(i);
        let _ = writeln!(w, "  facet normal {:e} {:e} {:e}", n[0], n[1], n[2]);
        w.push_str("    outer loop\n");
        for &v in t {
            let p = mesh.vertices[v as usize];
            let _ = writeln!(w, "      vertex {:e} {:e} {:e}", p[0], p[1], p[2]);
        }
        w.push_str("    endloop\n  endfacet\n");
    }
    let _ = writeln!(w, "endsolid {name}");
    out.extend_from_slice(w.as_bytes());
}
