//! Wavefront OBJ output: a comment header naming the hull, `v x y z` lines and 1-based
//! `f a b c` faces.

use std::fmt::Write as _;

use super::Mesh;

/// Appends `mesh` as OBJ to `out`, coordinates in full f64 precision (shortest round trip).
pub fn write(out: &mut Vec<u8>, mesh: &Mesh, name: &str) {
    let mut w = String::with_capacity(80 * mesh.vertices.len() + 30 * mesh.triangles.len() + 256);
    let one_line: String = name
        .chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect();
    let _ = writeln!(w, "# hullfit mesh: {one_line}");
    let _ = writeln!(
        w,
        "# {} vertices, {} triangles; x forward from the AP, y to starboard, z up",
        mesh.vertices.len(),
        mesh.triangles.len()
    );
    let object: String = one_line
        .chars()
        .map(|c| if c.is_whitespace() { '_' } else { c })
        .collect();
    let _ = writeln!(w, "o {}", if object.is_empty() { "hull" } else { &object });
    for p in &mesh.vertices {
        let _ = writeln!(w, "v {:e} {:e} {:e}", p[0], p[1], p[2]);
    }
    for t in &mesh.triangles {
        let _ = writeln!(w, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    out.extend_from_slice(w.as_bytes());
}
