//! The body plan as DXF (AutoCAD 2000, AC1015) with the fitted sections as exact splines.
//!
//! Coordinates: DXF X = transverse (forward stations at +y, aft stations mirrored to −y),
//! DXF Y = height above the baseline, Z = 0; all in hull units, drawn 1:1, with `$INSUNITS`
//! set from the hull's unit. Every piece of every fitted section is one SPLINE entity with the
//! fit's degree, its knots in clamped form (converted exactly by knot insertion, which CAD
//! programs expect) and its control points; nothing is approximated.
//!
//! Layers (ACI colour): `SECTIONS` (7), `WATERLINE` (5, the design waterline), `BASELINE` (3),
//! `CENTRELINE` (1), `GRID` (8, waterlines and buttocks), `TEXT` (2, station names, grid
//! labels, the title), and with the options `OFFSETS` (6, fit points as POINTs) and `CONTROL`
//! (30, control polygons as LWPOLYLINEs).

use std::path::Path;

use ::dxf::entities::{Entity, EntityType, Line, LwPolyline, ModelPoint, Spline, Text};
use ::dxf::enums::{AcadVersion, DrawingUnits, HorizontalTextJustification, Units as DxfUnits};
use ::dxf::tables::Layer;
use ::dxf::{Color, Drawing, LwPolylineVertex, Point};

use crate::fitted::FittedHull;
use crate::hull::{Hull, Units};
use crate::spline::Vec2;

use super::layout::{self, BodyPlanOptions, Plan, Side};
use super::{ExportError, write_atomic};

/// Layer names and ACI colours.
const LAYERS: [(&str, u8); 8] = [
    (SECTIONS, 7),
    (WATERLINE, 5),
    (BASELINE, 3),
    (CENTRELINE, 1),
    (GRID, 8),
    (TEXT, 2),
    (OFFSETS, 6),
    (CONTROL, 30),
];
const SECTIONS: &str = "SECTIONS";
const WATERLINE: &str = "WATERLINE";
const BASELINE: &str = "BASELINE";
const CENTRELINE: &str = "CENTRELINE";
const GRID: &str = "GRID";
const TEXT: &str = "TEXT";
const OFFSETS: &str = "OFFSETS";
const CONTROL: &str = "CONTROL";

/// The body plan of `hull` as an ASCII DXF file (see the module documentation for the
/// coordinates and layers). Stations whose fit failed are left out and named in the title
/// text. `opts.px_per_metre` does not apply (a DXF is drawn 1:1).
pub fn body_plan_dxf(
    hull: &Hull,
    fitted: &FittedHull,
    opts: &BodyPlanOptions,
) -> Result<Vec<u8>, ExportError> {
    let plan = layout::plan(hull, fitted, opts)?;
    let mut d = Drawing::new();
    d.header.version = AcadVersion::R2000;
    d.header.default_drawing_units = match hull.units {
        Units::Metre => DxfUnits::Meters,
        Units::Millimetre => DxfUnits::Millimeters,
        Units::Foot => DxfUnits::Feet,
    };
    d.header.drawing_units = match hull.units {
        Units::Foot => DrawingUnits::English,
        _ => DrawingUnits::Metric,
    };
    for (name, colour) in LAYERS {
        if (name == OFFSETS && !opts.points) || (name == CONTROL && !opts.control) {
            continue;
        }
        d.add_layer(Layer {
            name: name.to_string(),
            color: Color::from_index(colour),
            ..Layer::default()
        });
    }

    for c in &plan.curves {
        let sign = c.side.sign();
        for piece in c.section.pieces() {
            let clamped = piece.to_clamped();
            let mut s = Spline {
                degree_of_curve: clamped.degree() as i32,
                knot_values: clamped.knots().to_vec(),
                control_points: clamped
                    .control()
                    .iter()
                    .map(|q| point([sign * q[0], q[1]]))
                    .collect(),
                ..Spline::default()
            };
            s.set_is_planar(true);
            add(&mut d, SECTIONS, EntityType::Spline(s));
            if opts.control {
                let poly = LwPolyline {
                    vertices: piece
                        .control()
                        .iter()
                        .map(|q| LwPolylineVertex {
                            x: sign * q[0],
                            y: q[1],
                            ..LwPolylineVertex::default()
                        })
                        .collect(),
                    ..LwPolyline::default()
                };
                add(&mut d, CONTROL, EntityType::LwPolyline(poly));
            }
        }
        if opts.points {
            for &p in &hull.stations[c.station].points {
                let pt = ModelPoint::new(point(c.map(p)));
                add(&mut d, OFFSETS, EntityType::ModelPoint(pt));
            }
        }
    }
    if opts.points {
        // Show points as a cross the size of a third of the text height (not a 1-pixel dot).
        d.header.point_display_mode = 3;
        d.header.point_display_size = plan.text_height / 3.0;
    }

    draw_datums(&mut d, hull, &plan);
    let (lo, hi) = draw_texts(&mut d, hull, &plan);
    d.header.minimum_drawing_extents = Point::new(lo[0], lo[1], 0.0);
    d.header.maximum_drawing_extents = Point::new(hi[0], hi[1], 0.0);

    let mut out = Vec::new();
    d.save(&mut out)
        .map_err(|e| ExportError::Dxf(e.to_string()))?;
    Ok(out)
}

/// [`body_plan_dxf`] saved to `path` atomically.
pub fn write_body_plan_dxf(
    path: &Path,
    hull: &Hull,
    fitted: &FittedHull,
    opts: &BodyPlanOptions,
) -> Result<(), ExportError> {
    let bytes = body_plan_dxf(hull, fitted, opts)?;
    write_atomic(path, &bytes)
}

fn point(p: Vec2) -> Point {
    Point::new(p[0], p[1], 0.0)
}

fn add(d: &mut Drawing, layer: &str, specific: EntityType) {
    let mut e = Entity::new(specific);
    e.common.layer = layer.to_string();
    d.add_entity(e);
}

fn line(d: &mut Drawing, layer: &str, a: Vec2, b: Vec2) {
    add(d, layer, EntityType::Line(Line::new(point(a), point(b))));
}

/// Grid, baseline, centreline and design waterline.
fn draw_datums(d: &mut Drawing, hull: &Hull, plan: &Plan) {
    let w = plan.grid_half_width();
    let (bottom, top) = (plan.grid_bottom(), plan.grid_top());
    for z in plan.waterlines() {
        if z != 0.0 {
            line(d, GRID, [-w, z], [w, z]);
        }
    }
    for b in plan.buttocks() {
        if b != 0.0 {
            line(d, GRID, [b, bottom], [b, top]);
        }
    }
    line(d, BASELINE, [-w, 0.0], [w, 0.0]);
    line(d, CENTRELINE, [0.0, bottom], [0.0, top]);
    if let Some(t) = hull.design.draft {
        line(d, WATERLINE, [-w, t], [w, t]);
    }
}

/// A TEXT entity; `right` aligns its end (not its start) at `at`.
fn text(d: &mut Drawing, at: Vec2, height: f64, value: String, right: bool) {
    let mut t = Text {
        location: point(at),
        text_height: height,
        value,
        ..Text::default()
    };
    if right {
        // With a justification other than Left, CAD places the text by the second point.
        t.horizontal_text_justification = HorizontalTextJustification::Right;
        t.second_alignment_point = point(at);
    }
    add(d, TEXT, EntityType::Text(t));
}

/// Station names (with leaders), grid labels and the title lines below the drawing. Returns
/// the extents of everything drawn.
fn draw_texts(d: &mut Drawing, hull: &Hull, plan: &Plan) -> (Vec2, Vec2) {
    let h = plan.text_height;
    for l in &plan.labels {
        if l.leader {
            line(d, TEXT, l.target, l.at);
        }
        text(d, l.at, h, l.text.clone(), l.side == Side::Aft);
    }
    let w = plan.grid_half_width();
    let u = hull.units;
    for z in plan.waterlines() {
        let at = [-w - 0.5 * h, z - 0.4 * h];
        text(d, at, 0.8 * h, layout::length_text(z, u), true);
    }
    let mut lo = [-w, plan.grid_bottom()];
    let mut hi = [w, plan.grid_top()];
    if let Some(r) = plan.labels_rect() {
        lo = [lo[0].min(r.0[0]), lo[1].min(r.0[1])];
        hi = [hi[0].max(r.1[0]), hi[1].max(r.1[1])];
    }
    let mut lines = layout::title_lines(hull, plan);
    lines.push(format!(
        "Drawn 1:1 in {u}: X transverse (aft stations mirrored to -y), Y height above baseline; grid {}",
        layout::length_text(plan.grid_step, u)
    ));
    let mut y = plan.grid_bottom() - 2.5 * h;
    let x = -w;
    for (i, line) in lines.into_iter().enumerate() {
        let size = if i == 0 { 1.5 * h } else { h };
        y -= 1.6 * size;
        hi[0] = hi[0].max(x + layout::text_width(&line, size));
        text(d, [x, y], size, line, false);
    }
    lo[1] = lo[1].min(y - 0.5 * h);
    lo[0] = lo[0].min(-w - 0.5 * h - 6.0 * h);
    (lo, hi)
}
