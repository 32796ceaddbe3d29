//! Drawing the editor: a pure function of the state into a ratatui frame.
//!
//! Layout: the offset table on the left (stations above, the selected station's points
//! below), the plot in the centre (section, body plan or curvature), the per-station fit
//! table on the right (below the plot on narrow terminals), and the status line.

use ratatui::Frame;
use ratatui::layout::{Alignment, Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::canvas::{Canvas, Context, Line as CanvasLine, Points, Rectangle};
use ratatui::widgets::{Block, Borders, Cell as TableCell, Clear, Paragraph, Row, Table, Wrap};

use super::app::{
    App, Cell, CentreView, Confirm, ExportKind, Mode, Pane, PromptKind, StatusKind, file_label,
};
use super::keymap::Action;
use super::plot;
use crate::hull::Units;
use crate::hydro::Hydrostatics;
use crate::spline::Vec2;
use crate::spline::fit::bbox_diagonal;

/// The smallest terminal the editor draws in.
pub const MIN_SIZE: (u16, u16) = (60, 16);

/// From this width on the fit table gets its own column on the right.
const WIDE: u16 = 120;

/// Draws the whole screen.
pub fn view(app: &App, frame: &mut Frame) {
    let area = frame.area();
    if area.width < MIN_SIZE.0 || area.height < MIN_SIZE.1 {
        let text = format!(
            "Terminal too small ({}x{}): hullfit needs at least {}x{}. Enlarge the window, or q to quit.",
            area.width, area.height, MIN_SIZE.0, MIN_SIZE.1
        );
        frame.render_widget(
            Paragraph::new(text)
                .wrap(Wrap { trim: true })
                .alignment(Alignment::Center),
            area,
        );
        return;
    }
    let [main, status] = Layout::vertical([Constraint::Min(0), Constraint::Length(1)]).areas(area);
    if main.width >= WIDE {
        let [left, centre, right] = Layout::horizontal([
            Constraint::Length(30),
            Constraint::Min(20),
            Constraint::Length(47),
        ])
        .areas(main);
        draw_offsets(app, frame, left);
        draw_centre(app, frame, centre);
        let [table, hydro] =
            Layout::vertical([Constraint::Min(6), Constraint::Length(7)]).areas(right);
        draw_fit_table(app, frame, table);
        draw_hydro(app, frame, hydro);
    } else {
        let [left, centre] =
            Layout::horizontal([Constraint::Length(28), Constraint::Min(20)]).areas(main);
        let panel_rows = (main.height / 3).clamp(5, 9) + 2;
        let [plot_area, panel] =
            Layout::vertical([Constraint::Min(6), Constraint::Length(panel_rows)]).areas(centre);
        draw_offsets(app, frame, left);
        draw_centre(app, frame, plot_area);
        let [table, hydro] =
            Layout::vertical([Constraint::Min(3), Constraint::Length(2)]).areas(panel);
        draw_fit_table(app, frame, table);
        draw_hydro_lines(app, frame, hydro);
    }
    draw_status(app, frame, status);
    if let Mode::Confirm(q) = &app.mode {
        draw_confirm(app, frame, main, q);
    }
    if app.mode == Mode::ExportMenu {
        draw_export_menu(app, frame, main);
    }
    if let Some(scroll) = app.help {
        draw_help(app, frame, main, scroll);
    }
}

/// Decimals for lengths: about 1 ‰ of the hull's section size (3 for a ship in metres,
/// 0 for one in millimetres).
fn decimals(app: &App) -> usize {
    let pts: Vec<Vec2> = app
        .hull
        .stations
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .collect();
    let d = bbox_diagonal(&pts);
    if !(d > 0.0) {
        return 3;
    }
    (3.0 - d.log10().floor()).clamp(0.0, 6.0) as usize
}

/// `v` with up to `n` significant digits, switching to exponent form for very small or
/// large values.
fn sig(v: f64, n: usize) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    if !v.is_finite() {
        return format!("{v}");
    }
    let mag = v.abs().log10().floor() as i32;
    if !(-3..6).contains(&mag) {
        return format!("{:.*e}", n.saturating_sub(1).min(2), v);
    }
    let decimals = (n as i32 - 1 - mag).max(0) as usize;
    format!("{v:.decimals$}")
}

fn block<'a>(app: &App, title: impl Into<Line<'a>>, focused: bool) -> Block<'a> {
    let b = Block::default().borders(Borders::ALL).title(title);
    if focused {
        b.border_style(app.look.focus())
    } else {
        b
    }
}

/// The first row to show so that `selected` sits near the middle of `visible` rows.
fn scroll_offset(selected: usize, total: usize, visible: usize) -> usize {
    if total <= visible || visible == 0 {
        return 0;
    }
    selected.saturating_sub(visible / 2).min(total - visible)
}

fn editing(app: &App) -> Option<(Cell, &str)> {
    match &app.mode {
        Mode::Edit { cell, buffer } => Some((*cell, buffer.as_str())),
        _ => None,
    }
}

/// One table cell: the value, or the edit buffer when the cell is being edited.
fn value_cell<'a>(app: &App, text: String, this: Cell, is_cursor: bool) -> TableCell<'a> {
    if let Some((cell, buffer)) = editing(app)
        && cell == this
    {
        return TableCell::from(Line::from(vec![
            Span::styled(buffer.to_string(), app.look.cursor()),
            Span::styled("▏", app.look.cursor()),
        ]));
    }
    let c = TableCell::from(Line::from(text).alignment(Alignment::Right));
    if is_cursor {
        c.style(app.look.cursor())
    } else {
        c
    }
}

fn draw_offsets(app: &App, frame: &mut Frame, area: Rect) {
    let n = app.hull.stations.len() as u16;
    let want = n.saturating_add(3).max(5);
    let stations_h = want.min(area.height * 2 / 5).max(5);
    let [top, bottom] =
        Layout::vertical([Constraint::Length(stations_h), Constraint::Min(3)]).areas(area);
    draw_stations(app, frame, top);
    draw_points(app, frame, bottom);
}

fn draw_stations(app: &App, frame: &mut Frame, area: Rect) {
    let focused = app.pane == Pane::Stations && matches!(app.mode, Mode::Table | Mode::Edit { .. });
    let units = app.hull.units.as_str();
    let title = format!(" Stations ({}) ", app.hull.stations.len());
    let b = block(app, title, focused);
    let inner = b.inner(area);
    frame.render_widget(b, area);
    if app.hull.stations.is_empty() {
        let hint = format!(
            "No stations yet.\n{} adds one.",
            app.keymap.first_key(Action::AddStation)
        );
        frame.render_widget(Paragraph::new(hint).style(app.look.dim()), inner);
        return;
    }
    let dec = decimals(app);
    let visible = inner.height.saturating_sub(1) as usize;
    let total = app.hull.stations.len();
    let first = scroll_offset(app.sel.station, total, visible);
    let rows = (first..total.min(first + visible)).map(|i| {
        let st = &app.hull.stations[i];
        let selected = i == app.sel.station;
        let cursor = |col: usize| focused && selected && app.sel.station_col == col;
        let name_cell = if let Some((Cell::StationName(k), buffer)) = editing(app)
            && k == i
        {
            TableCell::from(Span::styled(format!("{buffer}▏"), app.look.cursor()))
        } else {
            let c = TableCell::from(app.hull.station_name(i));
            if cursor(0) {
                c.style(app.look.cursor())
            } else {
                c
            }
        };
        let row = Row::new(vec![
            TableCell::from(Line::from(i.to_string()).alignment(Alignment::Right)),
            name_cell,
            value_cell(app, format!("{:.dec$}", st.x), Cell::StationX(i), cursor(1)),
            TableCell::from(Line::from(st.points.len().to_string()).alignment(Alignment::Right)),
        ]);
        if selected {
            row.style(app.look.row())
        } else {
            row
        }
    });
    let header = Row::new(vec![
        TableCell::from(Line::from("#").alignment(Alignment::Right)),
        TableCell::from("name"),
        TableCell::from(Line::from(format!("x {units}")).alignment(Alignment::Right)),
        TableCell::from(Line::from("pts").alignment(Alignment::Right)),
    ])
    .style(app.look.header());
    let table = Table::new(
        rows,
        [
            Constraint::Length(3),
            Constraint::Min(6),
            Constraint::Length(9),
            Constraint::Length(3),
        ],
    )
    .header(header);
    frame.render_widget(table, inner);
}

fn draw_points(app: &App, frame: &mut Frame, area: Rect) {
    let focused = app.pane == Pane::Points && matches!(app.mode, Mode::Table | Mode::Edit { .. });
    let units = app.hull.units.as_str();
    let Some(st) = app.station() else {
        let b = block(app, " Points ", focused);
        frame.render_widget(b, area);
        return;
    };
    let i = app.sel.station;
    let hand = if st.control.is_some() { " hand" } else { "" };
    // The selected point's distance from the curve, for fairing point by point.
    let error = app
        .fitted
        .stations
        .get(i)
        .and_then(|s| s.result.as_ref().ok())
        .and_then(|f| f.errors.get(app.sel.point))
        .map(|e| Span::styled(format!("err {e:.1e} "), app.look.dim()));
    let mut title = vec![Span::raw(format!(
        " {} ({}){hand} ",
        app.hull.station_name(i),
        st.points.len()
    ))];
    title.extend(error);
    let b = block(app, Line::from(title), focused);
    let inner = b.inner(area);
    frame.render_widget(b, area);
    if st.points.is_empty() {
        let hint = format!(
            "No points.\n{} inserts one.",
            app.keymap.first_key(Action::InsertBelow)
        );
        frame.render_widget(Paragraph::new(hint).style(app.look.dim()), inner);
        return;
    }
    let dec = decimals(app);
    let visible = inner.height.saturating_sub(1) as usize;
    let total = st.points.len();
    let first = scroll_offset(app.sel.point, total, visible);
    let rows = (first..total.min(first + visible)).map(|j| {
        let p = st.points[j];
        let selected = j == app.sel.point;
        let cursor = |col: usize| focused && selected && app.sel.point_col == col;
        let knuckle = if st.knuckles.contains(&j) { "K" } else { "" };
        let row = Row::new(vec![
            TableCell::from(Line::from(j.to_string()).alignment(Alignment::Right)),
            value_cell(
                app,
                format!("{:.dec$}", p[0]),
                Cell::PointY(i, j),
                cursor(0),
            ),
            value_cell(
                app,
                format!("{:.dec$}", p[1]),
                Cell::PointZ(i, j),
                cursor(1),
            ),
            TableCell::from(knuckle),
        ]);
        if selected {
            row.style(app.look.row())
        } else {
            row
        }
    });
    let header = Row::new(vec![
        TableCell::from(Line::from("#").alignment(Alignment::Right)),
        TableCell::from(Line::from(format!("y {units}")).alignment(Alignment::Right)),
        TableCell::from(Line::from(format!("z {units}")).alignment(Alignment::Right)),
        TableCell::from("K"),
    ])
    .style(app.look.header());
    let table = Table::new(
        rows,
        [
            Constraint::Length(3),
            Constraint::Length(9),
            Constraint::Length(9),
            Constraint::Length(1),
        ],
    )
    .header(header);
    frame.render_widget(table, inner);
}

fn draw_centre(app: &App, frame: &mut Frame, area: Rect) {
    match app.view {
        CentreView::Section => draw_section(app, frame, area),
        CentreView::BodyPlan => draw_body_plan(app, frame, area),
        CentreView::Curvature => draw_curvature(app, frame, area),
    }
}

/// Splits a plot block's inner area into the canvas, the left axis labels and the bottom
/// axis labels.
fn plot_areas(inner: Rect) -> (Rect, Rect, Rect) {
    let [left, rest] = Layout::horizontal([Constraint::Length(7), Constraint::Min(1)]).areas(inner);
    let [canvas, bottom] =
        Layout::vertical([Constraint::Min(1), Constraint::Length(1)]).areas(rest);
    let [left, _] = Layout::vertical([Constraint::Min(1), Constraint::Length(1)]).areas(left);
    (canvas, left, bottom)
}

/// Tick labels along the bottom (x) and left (y) edges of a canvas with these bounds.
fn draw_ticks(app: &App, frame: &mut Frame, areas: (Rect, Rect, Rect), bx: [f64; 2], by: [f64; 2]) {
    let (canvas, left, bottom) = areas;
    let style = app.look.dim();
    let sx = plot::nice_step(bx[1] - bx[0], (canvas.width / 10).max(2) as usize);
    let buf = frame.buffer_mut();
    let mut last_end = 0u16;
    for v in plot::ticks(bx[0], bx[1], sx) {
        let Some((cx, _)) = canvas_cell(bx, by, canvas, app.look.marker, [v, by[0]]) else {
            continue;
        };
        let label = plot::tick_label(v, sx);
        let w = label.chars().count() as u16;
        let x = cx.saturating_sub(w / 2).max(bottom.x);
        if x + w > bottom.right() || (last_end > 0 && x <= last_end) {
            continue;
        }
        buf.set_string(x, bottom.y, &label, style);
        last_end = x + w;
    }
    let sy = plot::nice_step(by[1] - by[0], (canvas.height / 3).max(2) as usize);
    for v in plot::ticks(by[0], by[1], sy) {
        let Some((_, cy)) = canvas_cell(bx, by, canvas, app.look.marker, [bx[0], v]) else {
            continue;
        };
        let row = cy - canvas.y;
        if row >= left.height {
            continue;
        }
        let label = plot::tick_label(v, sy);
        let w = label.chars().count() as u16;
        let x = left.right().saturating_sub(w + 1).max(left.x);
        buf.set_string(x, left.y + row, format!("{label} ┤"), style);
    }
}

/// The size of one canvas dot in data units, for markers a few dots across.
fn dot_size(bx: [f64; 2], canvas: Rect, app: &App) -> f64 {
    let per_cell = match app.look.marker {
        super::theme::PlotMarker::Braille => 2.0,
        super::theme::PlotMarker::HalfBlock | super::theme::PlotMarker::Dot => 1.0,
    };
    (bx[1] - bx[0]) / (f64::from(canvas.width.max(1)) * per_cell)
}

fn polyline(ctx: &mut Context, pts: &[Vec2], color: ratatui::style::Color, mirror: f64) {
    for w in pts.windows(2) {
        ctx.draw(&CanvasLine::new(
            mirror * w[0][0],
            w[0][1],
            mirror * w[1][0],
            w[1][1],
            color,
        ));
    }
}

fn draw_section(app: &App, frame: &mut Frame, area: Rect) {
    let Some(st) = app.station() else {
        let b = block(app, " Section ", false);
        let inner = b.inner(area);
        frame.render_widget(b, area);
        frame.render_widget(
            Paragraph::new("A new, empty hull: add the first station.").style(app.look.dim()),
            inner,
        );
        return;
    };
    let i = app.sel.station;
    let fit = app.fitted.stations.get(i).map(|s| &s.result);
    let dec = decimals(app);
    let units = app.hull.units.as_str();
    let mut title = vec![Span::raw(format!(
        " {}  x = {:.dec$} {units} ",
        app.hull.station_name(i),
        st.x
    ))];
    match fit {
        Some(Ok(f)) => title.push(Span::styled(
            format!("rms {:.2e}  max {:.2e} ", f.rms, f.max_error),
            app.look.dim(),
        )),
        Some(Err(e)) => title.push(Span::styled(format!(" fit failed: {e} "), app.look.error())),
        None => {}
    }
    let b = block(app, Line::from(title), app.mode == Mode::Control);
    let inner = b.inner(area);
    frame.render_widget(b, area);
    let areas = plot_areas(inner);
    let canvas_area = areas.0;

    let section = fit.and_then(|r| r.as_ref().ok()).map(|f| &f.section);
    let curves =
        section.map(|s| plot::section_polylines(s, 24 * s.pieces()[0].segments().len().max(4)));
    let control = app.control_points();
    let draft = app.hull.design.draft;
    let mut extent: Vec<Vec2> = st.points.clone();
    extent.extend(curves.iter().flatten().flatten().copied());
    // The control points of an unclamped spline lie well outside the curve: they set the
    // scale only where they are being edited.
    if app.mode == Mode::Control {
        extent.extend(control.iter().flat_map(|(c, _)| c.iter().copied()));
    }
    extent.push([0.0, extent.first().map_or(0.0, |p| p[1])]);
    if let Some(t) = draft {
        extent.push([0.0, t]);
    }
    let Some((lo, hi)) = plot::bbox(extent) else {
        return;
    };
    let (bx, by) = plot::true_aspect_bounds(lo, hi, canvas_area.width, canvas_area.height);
    let dot = dot_size(bx, canvas_area, app);
    let look = app.look;
    let sel_point = st.points.get(app.sel.point).copied();
    let control_mode = app.mode == Mode::Control;
    let sel_control = control
        .as_ref()
        .and_then(|(c, _)| c.get(app.sel.control).copied());
    let canvas = Canvas::default()
        .marker(app.look.marker.symbol())
        .x_bounds(bx)
        .y_bounds(by)
        .paint(|ctx| {
            ctx.draw(&CanvasLine::new(0.0, by[0], 0.0, by[1], look.axis()));
            ctx.draw(&CanvasLine::new(bx[0], 0.0, bx[1], 0.0, look.axis()));
            if let Some(t) = draft {
                ctx.draw(&CanvasLine::new(bx[0], t, bx[1], t, look.waterline()));
            }
            if let Some((c, pieces)) = &control {
                let mut start = 0;
                for &n in pieces {
                    let end = (start + n).min(c.len());
                    polyline(ctx, &c[start..end], look.polygon(), 1.0);
                    start = end;
                }
            }
            ctx.layer();
            for piece in curves.iter().flatten() {
                polyline(ctx, piece, look.curve(), 1.0);
            }
            ctx.layer();
            for p in &st.points {
                let d = dot;
                let coords = [
                    (p[0], p[1]),
                    (p[0] - d, p[1]),
                    (p[0] + d, p[1]),
                    (p[0], p[1] - d),
                    (p[0], p[1] + d),
                ];
                ctx.draw(&Points {
                    coords: &coords,
                    color: look.points(),
                });
            }
            if let Some((c, _)) = &control {
                for p in c {
                    ctx.draw(&Rectangle {
                        x: p[0] - dot,
                        y: p[1] - dot,
                        width: 2.0 * dot,
                        height: 2.0 * dot,
                        color: look.control(),
                    });
                }
            }
        });
    frame.render_widget(canvas, canvas_area);
    // Labels and highlights go straight into the buffer, in the cells the canvas put the
    // points in (its own labels use a slightly different mapping).
    let buf = frame.buffer_mut();
    let marker = app.look.marker;
    if let Some(t) = draft
        && let Some((_, row)) = canvas_cell(bx, by, canvas_area, marker, [bx[0], t])
    {
        let x = canvas_area.right().saturating_sub(3);
        buf.set_string(x, row, "WL", Style::new().fg(look.waterline()));
    }
    let highlight = Style::new()
        .fg(look.selected())
        .add_modifier(Modifier::BOLD);
    let (glyph, at) = if control_mode {
        ("◆", sel_control)
    } else {
        ("●", sel_point)
    };
    if let Some((col, row)) = at.and_then(|p| canvas_cell(bx, by, canvas_area, marker, p)) {
        buf.set_string(col, row, glyph, highlight);
    }
    draw_ticks(app, frame, areas, bx, by);
}

/// The cell of the canvas in `area` that the canvas paints the point `p` in (the same
/// arithmetic as ratatui's painter), None outside the bounds.
fn canvas_cell(
    bx: [f64; 2],
    by: [f64; 2],
    area: Rect,
    marker: super::theme::PlotMarker,
    p: Vec2,
) -> Option<(u16, u16)> {
    let (per_x, per_y) = match marker {
        super::theme::PlotMarker::Braille => (2.0, 4.0),
        super::theme::PlotMarker::HalfBlock => (1.0, 2.0),
        super::theme::PlotMarker::Dot => (1.0, 1.0),
    };
    let (w, h) = (bx[1] - bx[0], by[1] - by[0]);
    let inside = p[0] >= bx[0] && p[0] <= bx[1] && p[1] >= by[0] && p[1] <= by[1];
    if !(inside && w > 0.0 && h > 0.0) {
        return None;
    }
    let dots_x = f64::from(area.width) * per_x;
    let dots_y = f64::from(area.height) * per_y;
    let dx = ((p[0] - bx[0]) * (dots_x - 1.0) / w).floor();
    let dy = ((by[1] - p[1]) * (dots_y - 1.0) / h).floor();
    let col = (dx / per_x) as u16;
    let row = (dy / per_y) as u16;
    Some((
        area.x + col.min(area.width - 1),
        area.y + row.min(area.height - 1),
    ))
}

/// Where the body plan splits aft (left) from forward (right): amidships.
fn midship_x(app: &App) -> f64 {
    match (app.hull.design.lpp, app.hull.x_range()) {
        (Some(l), _) => 0.5 * l,
        (None, Some((a, b))) => 0.5 * (a + b),
        (None, None) => 0.0,
    }
}

fn draw_body_plan(app: &App, frame: &mut Frame, area: Rect) {
    let b = block(
        app,
        Line::from(vec![
            Span::raw(" Body plan "),
            Span::styled("aft ← │ → forward ", app.look.dim()),
        ]),
        false,
    );
    let inner = b.inner(area);
    frame.render_widget(b, area);
    let areas = plot_areas(inner);
    let canvas_area = areas.0;
    let mid = midship_x(app);
    // Aft sections on the left (mirrored), forward ones on the right; amidships on both.
    let sides = |x: f64| -> Vec<f64> {
        let tol = 1e-9 * mid.abs().max(1.0);
        if (x - mid).abs() <= tol {
            vec![-1.0, 1.0]
        } else if x < mid {
            vec![-1.0]
        } else {
            vec![1.0]
        }
    };
    let curves: Vec<(usize, Vec<f64>, Vec<Vec<Vec2>>)> = app
        .fitted
        .stations
        .iter()
        .enumerate()
        .filter_map(|(i, s)| {
            s.section()
                .map(|sec| (i, sides(s.x), plot::section_polylines(sec, 48)))
        })
        .collect();
    let mut extent: Vec<Vec2> = Vec::new();
    for (_, signs, pieces) in &curves {
        for p in pieces.iter().flatten() {
            for s in signs {
                extent.push([s * p[0], p[1]]);
            }
        }
    }
    if extent.is_empty() {
        frame.render_widget(
            Paragraph::new("No fitted sections to draw.").style(app.look.dim()),
            canvas_area,
        );
        return;
    }
    let ymax = extent.iter().fold(0.0f64, |a, p| a.max(p[0].abs()));
    extent.push([-ymax, 0.0]);
    extent.push([ymax, 0.0]);
    if let Some(t) = app.hull.design.draft {
        extent.push([0.0, t]);
    }
    let Some((lo, hi)) = plot::bbox(extent) else {
        return;
    };
    let (bx, by) = plot::true_aspect_bounds(lo, hi, canvas_area.width, canvas_area.height);
    let look = app.look;
    let selected = app.sel.station;
    let draft = app.hull.design.draft;
    let canvas = Canvas::default()
        .marker(app.look.marker.symbol())
        .x_bounds(bx)
        .y_bounds(by)
        .paint(|ctx| {
            ctx.draw(&CanvasLine::new(0.0, by[0], 0.0, by[1], look.axis()));
            ctx.draw(&CanvasLine::new(bx[0], 0.0, bx[1], 0.0, look.axis()));
            if let Some(t) = draft {
                ctx.draw(&CanvasLine::new(bx[0], t, bx[1], t, look.waterline()));
            }
            ctx.layer();
            for (i, signs, pieces) in &curves {
                if *i == selected {
                    continue;
                }
                for s in signs {
                    for piece in pieces {
                        polyline(ctx, piece, look.other(), *s);
                    }
                }
            }
            ctx.layer();
            for (i, signs, pieces) in &curves {
                if *i != selected {
                    continue;
                }
                for s in signs {
                    for piece in pieces {
                        polyline(ctx, piece, look.selected(), *s);
                    }
                }
            }
        });
    frame.render_widget(canvas, canvas_area);
    draw_ticks(app, frame, areas, bx, by);
}

fn draw_curvature(app: &App, frame: &mut Frame, area: Rect) {
    let i = app.sel.station;
    let units = app.hull.units.as_str();
    let name = app.hull.station_name(i);
    let b = block(
        app,
        format!(" {name} curvature (1/{units}) along the girth ({units}) "),
        false,
    );
    let inner = b.inner(area);
    frame.render_widget(b, area);
    let Some(section) = app.fitted.stations.get(i).and_then(|s| s.section()) else {
        frame.render_widget(
            Paragraph::new("No fitted curve at this station.").style(app.look.dim()),
            inner,
        );
        return;
    };
    let areas = plot_areas(inner);
    let canvas_area = areas.0;
    let profile = plot::curvature_profile(section, usize::from(canvas_area.width).max(20));
    let girth = profile
        .last()
        .and_then(|p| p.last())
        .map_or(1.0, |&(s, _)| s);
    let (mut kmin, mut kmax) = profile
        .iter()
        .flatten()
        .filter(|(_, k)| k.is_finite())
        .fold((0.0f64, 0.0f64), |(a, b), &(_, k)| (a.min(k), b.max(k)));
    if kmax - kmin <= 0.0 {
        kmin -= 1.0;
        kmax += 1.0;
    }
    let pad = 0.08 * (kmax - kmin);
    let bx = [0.0, if girth > 0.0 { girth } else { 1.0 }];
    let by = [kmin - pad, kmax + pad];
    let look = app.look;
    let canvas = Canvas::default()
        .marker(app.look.marker.symbol())
        .x_bounds(bx)
        .y_bounds(by)
        .paint(|ctx| {
            ctx.draw(&CanvasLine::new(bx[0], 0.0, bx[1], 0.0, look.axis()));
            // The knuckles: where one piece ends and the next begins.
            for piece in profile.iter().skip(1) {
                if let Some(&(s, _)) = piece.first() {
                    ctx.draw(&CanvasLine::new(s, by[0], s, by[1], look.polygon()));
                }
            }
            ctx.layer();
            for piece in &profile {
                for w in piece.windows(2) {
                    if w[0].1.is_finite() && w[1].1.is_finite() {
                        ctx.draw(&CanvasLine::new(
                            w[0].0,
                            w[0].1,
                            w[1].0,
                            w[1].1,
                            look.curve(),
                        ));
                    }
                }
            }
        });
    frame.render_widget(canvas, canvas_area);
    draw_ticks(app, frame, areas, bx, by);
}

fn draw_fit_table(app: &App, frame: &mut Frame, area: Rect) {
    let units = app.hull.units.as_str();
    let b = block(app, format!(" Fit per station ({units}, {units}²) "), false);
    let inner = b.inner(area);
    frame.render_widget(b, area);
    let total = app.fitted.stations.len();
    if total == 0 {
        frame.render_widget(
            Paragraph::new("Nothing fitted yet.").style(app.look.dim()),
            inner,
        );
        return;
    }
    let visible = inner.height.saturating_sub(1) as usize;
    let first = scroll_offset(app.sel.station, total, visible);
    let rows = (first..total.min(first + visible)).map(|i| {
        let name = app.hull.station_name(i);
        let row = match &app.fitted.stations[i].result {
            Ok(f) => {
                let points = app.hull.stations.get(i).map_or(&[][..], |s| &s.points[..]);
                let tol = app.hull.fit_settings(i).tolerance * bbox_diagonal(points);
                let outlier = f.max_error > tol;
                let cps: usize = f.section.pieces().iter().map(|p| p.control().len()).sum();
                let flag = match (outlier, f.hand_set) {
                    (true, _) => "!",
                    (false, true) => "h",
                    _ => "",
                };
                let r = Row::new(vec![
                    TableCell::from(name),
                    right(format!("{:.1e}", f.rms)),
                    right(format!("{:.1e}", f.max_error)),
                    right(sig(f.area, 6)),
                    right(sig(f.arc_length, 5)),
                    right(cps.to_string()),
                    TableCell::from(flag),
                ]);
                if outlier {
                    r.style(app.look.error())
                } else {
                    r
                }
            }
            Err(e) => Row::new(vec![
                TableCell::from(name),
                TableCell::from(format!("fit failed: {e}")),
            ])
            .style(app.look.error()),
        };
        if i == app.sel.station {
            row.style(app.look.row())
        } else {
            row
        }
    });
    let header = Row::new(vec![
        TableCell::from("stn"),
        right("rms".into()),
        right("max".into()),
        right("area".into()),
        right("girth".into()),
        right("cp".into()),
        TableCell::from(""),
    ])
    .style(app.look.header());
    let table = Table::new(
        rows,
        [
            Constraint::Min(4),
            Constraint::Length(7),
            Constraint::Length(7),
            Constraint::Length(8),
            Constraint::Length(7),
            Constraint::Length(3),
            Constraint::Length(1),
        ],
    )
    .header(header);
    frame.render_widget(table, inner);
}

/// Hydrostatics at the design draft as (label, value, unit) rows.
fn hydro_rows(app: &App, h: &Hydrostatics) -> Vec<(&'static str, String, String)> {
    let u = app.hull.units.as_str();
    let dec = decimals(app);
    let len = |v: f64| format!("{v:.dec$}");
    // ρ·V is tonnes only for a hull in metres (the contract reports no other).
    let displacement = if app.hull.units == Units::Metre {
        (sig(h.displacement, 6), "t".to_string())
    } else {
        ("—".to_string(), String::new())
    };
    vec![
        ("volume", sig(h.volume, 6), format!("{u}³")),
        ("displ.", displacement.0, displacement.1),
        ("LCB", len(h.lcb), u.to_string()),
        ("KB", len(h.vcb), u.to_string()),
        ("WPA", sig(h.wpa, 6), format!("{u}²")),
        ("LCF", len(h.lcf), u.to_string()),
        ("BMt", len(h.bmt), u.to_string()),
        ("BMl", sig(h.bml, 5), u.to_string()),
    ]
}

fn coefficients(h: &Hydrostatics) -> String {
    format!(
        "Cb {:.4}  Cm {:.4}  Cp {:.4}  Cwp {:.4}",
        h.cb, h.cm, h.cp, h.cwp
    )
}

/// The hydrostatics panel (wide layout).
fn draw_hydro(app: &App, frame: &mut Frame, area: Rect) {
    let dec = decimals(app);
    let units = app.hull.units.as_str();
    let title = match app.hull.design.draft {
        Some(t) => format!(" Hydrostatics at T = {t:.dec$} {units} "),
        None => " Hydrostatics ".to_string(),
    };
    let b = block(app, title, false);
    let inner = b.inner(area);
    frame.render_widget(b, area);
    let lines = match &app.hydro {
        None => vec![Line::from(Span::styled(
            "No design draft: set draft in [design].",
            app.look.dim(),
        ))],
        Some(Err(e)) => vec![Line::from(Span::styled(e.clone(), app.look.error()))],
        Some(Ok(h)) => {
            let rows = hydro_rows(app, h);
            let mut lines: Vec<Line> = rows
                .chunks(2)
                .map(|pair| {
                    let cell = |(label, value, unit): &(&str, String, String)| {
                        vec![
                            Span::styled(format!("{label:<6}"), app.look.dim()),
                            Span::raw(format!("{value:>9} ")),
                            Span::styled(format!("{unit:<3}"), app.look.dim()),
                        ]
                    };
                    let mut spans = cell(&pair[0]);
                    if let Some(second) = pair.get(1) {
                        spans.push(Span::raw("  "));
                        spans.extend(cell(second));
                    }
                    Line::from(spans)
                })
                .collect();
            lines.push(Line::from(coefficients(h)));
            lines
        }
    };
    frame.render_widget(Paragraph::new(lines).wrap(Wrap { trim: true }), inner);
}

/// Two lines of hydrostatics under the fit table (narrow layout).
fn draw_hydro_lines(app: &App, frame: &mut Frame, area: Rect) {
    let lines = match &app.hydro {
        None => vec![Line::from(Span::styled(
            "no design draft: no hydrostatics",
            app.look.dim(),
        ))],
        Some(Err(e)) => vec![Line::from(Span::styled(e.clone(), app.look.error()))],
        Some(Ok(h)) => {
            let dec = decimals(app);
            let u = app.hull.units.as_str();
            vec![
                Line::from(format!(
                    "T {:.dec$}  V {} {u}³  LCB {:.dec$}  KB {:.dec$}",
                    h.draft,
                    sig(h.volume, 6),
                    h.lcb,
                    h.vcb
                )),
                Line::from(coefficients(h)),
            ]
        }
    };
    frame.render_widget(Paragraph::new(lines).wrap(Wrap { trim: true }), area);
}

fn right<'a>(text: String) -> TableCell<'a> {
    TableCell::from(Line::from(text).alignment(Alignment::Right))
}

fn cell_label(app: &App, cell: Cell) -> String {
    match cell {
        Cell::StationName(i) => format!("name of station {i}"),
        Cell::StationX(i) => format!("{} x", app.hull.station_name(i)),
        Cell::PointY(i, j) => format!("{} y[{j}]", app.hull.station_name(i)),
        Cell::PointZ(i, j) => format!("{} z[{j}]", app.hull.station_name(i)),
    }
}

fn draw_status(app: &App, frame: &mut Frame, area: Rect) {
    let look = app.look;
    let mut spans = vec![Span::styled(
        format!(" {} ", app.mode.label()),
        look.badge(),
    )];
    let dirty = if app.dirty() { " [+]" } else { "" };
    spans.push(Span::raw(format!(
        " {}{dirty} │ ",
        file_label(app.file.as_deref())
    )));
    let units = app.hull.units.as_str();
    match &app.mode {
        Mode::Edit { cell, .. } => spans.push(Span::styled(
            format!(
                "{}: Enter commits and moves down, Tab right, Esc cancels",
                cell_label(app, *cell)
            ),
            look.dim(),
        )),
        Mode::Command(buffer) => {
            spans.push(Span::raw(format!(":{buffer}")));
            spans.push(Span::styled("▏", look.cursor()));
        }
        Mode::Prompt { kind, buffer } => {
            let q = match kind {
                PromptKind::AddStation => format!("x of the new station ({units}): "),
                PromptKind::SaveAs => "save as: ".to_string(),
                PromptKind::ExportPath(k) => format!("write the {} to: ", k.label()),
            };
            spans.push(Span::styled(q, look.header()));
            spans.push(Span::raw(buffer.clone()));
            spans.push(Span::styled("▏", look.cursor()));
        }
        Mode::Confirm(q) => spans.push(Span::styled(confirm_text(q), look.header())),
        Mode::ExportMenu => spans.push(Span::styled(
            format!(
                "export: 1 to {} chooses, Esc cancels",
                ExportKind::ALL.len()
            ),
            look.header(),
        )),
        Mode::Table | Mode::Control => {
            if let Some(s) = &app.status {
                let style = match s.kind {
                    StatusKind::Info => look.info(),
                    StatusKind::Error => look.error(),
                };
                spans.push(Span::styled(s.text.clone(), style));
            }
        }
    }
    let pending: String = app.pending_keys().iter().map(ToString::to_string).collect();
    let hint = if pending.is_empty() {
        format!("{} help ", app.keymap.first_key(Action::Help))
    } else {
        format!("{pending}… ")
    };
    let [left, right_area] = Layout::horizontal([
        Constraint::Min(1),
        Constraint::Length(hint.chars().count() as u16),
    ])
    .areas(area);
    frame.render_widget(Paragraph::new(Line::from(spans)), left);
    frame.render_widget(Paragraph::new(Span::styled(hint, look.dim())), right_area);
}

fn confirm_text(q: &Confirm) -> String {
    match q {
        Confirm::QuitUnsaved => "Unsaved changes. Quit and lose them? (y/n)".to_string(),
        Confirm::Overwrite {
            path,
            changed_on_disk: true,
        } => format!(
            "{} changed on disk since it was read. Overwrite it? (y/n)",
            path.display()
        ),
        Confirm::Overwrite { path, .. } => {
            format!("{} exists. Overwrite it? (y/n)", path.display())
        }
        Confirm::ExportOverwrite { path, .. } => {
            format!("{} exists. Overwrite it? (y/n)", path.display())
        }
        Confirm::Recover(h) => format!(
            "Unsaved work from an earlier session was found ({} stations). Recover it? (y/n)",
            h.stations.len()
        ),
    }
}

fn popup(area: Rect, width: u16, height: u16) -> Rect {
    let w = width.min(area.width);
    let h = height.min(area.height);
    Rect {
        x: area.x + (area.width - w) / 2,
        y: area.y + (area.height - h) / 2,
        width: w,
        height: h,
    }
}

fn draw_export_menu(app: &App, frame: &mut Frame, area: Rect) {
    let mut lines: Vec<Line> = ExportKind::ALL
        .iter()
        .enumerate()
        .map(|(i, k)| {
            let default = super::app::default_export_path(app.file.as_deref(), *k);
            Line::from(vec![
                Span::styled(format!(" {} ", i + 1), app.look.cursor()),
                Span::raw(format!(" {:<14}", k.label())),
                Span::styled(default.display().to_string(), app.look.dim()),
            ])
        })
        .collect();
    lines.push(Line::from(""));
    lines.push(Line::from(Span::styled(
        "the file name is asked next; Esc cancels",
        app.look.dim(),
    )));
    let r = popup(area, 56, lines.len() as u16 + 2);
    frame.render_widget(Clear, r);
    let b = Block::default()
        .borders(Borders::ALL)
        .title(" Export ")
        .border_style(app.look.focus());
    frame.render_widget(Paragraph::new(lines).block(b), r);
}

fn draw_confirm(app: &App, frame: &mut Frame, area: Rect, q: &Confirm) {
    let text = confirm_text(q);
    let width = (text.chars().count() as u16 + 4)
        .min(area.width.saturating_sub(4))
        .max(30);
    let lines = (text.chars().count() as u16).div_ceil(width.saturating_sub(2).max(1)) + 2;
    let r = popup(area, width, lines + 2);
    frame.render_widget(Clear, r);
    let b = Block::default()
        .borders(Borders::ALL)
        .title(" Confirm ")
        .border_style(app.look.focus());
    frame.render_widget(
        Paragraph::new(vec![
            Line::from(text),
            Line::from(""),
            Line::from(Span::styled("y yes   n / Esc no", app.look.dim())),
        ])
        .wrap(Wrap { trim: true })
        .block(b),
        r,
    );
}

/// The help overlay's text: every binding of the keymap, then the fixed keys of text entry.
pub fn help_lines(app: &App) -> Vec<Line<'static>> {
    let look = app.look;
    let mut lines = Vec::new();
    for (ctx, rows) in app.keymap.help() {
        lines.push(Line::from(Span::styled(ctx.title(), look.header())));
        for (keys, what) in rows {
            lines.push(Line::from(vec![
                Span::styled(
                    format!("  {keys:<16}"),
                    Style::new().add_modifier(Modifier::BOLD),
                ),
                Span::raw(what),
            ]));
        }
        lines.push(Line::from(""));
    }
    lines.push(Line::from(Span::styled(
        "Typing into a cell",
        look.header(),
    )));
    for (keys, what) in [
        ("0-9 - .", "start typing a new value over the cell"),
        ("Enter", "commit and move down (Tab: commit and move right)"),
        ("Esc", "cancel the edit"),
        ("Backspace, Ctrl-u", "delete a character, clear"),
    ] {
        lines.push(Line::from(vec![
            Span::styled(
                format!("  {keys:<16}"),
                Style::new().add_modifier(Modifier::BOLD),
            ),
            Span::raw(what),
        ]));
    }
    lines.push(Line::from(""));
    lines.push(Line::from(Span::styled("Command line (:)", look.header())));
    for (keys, what) in [
        (":w [FILE]", "save (as FILE)"),
        (":wq, :x", "save and quit"),
        (":q, :q!", "quit (q! without asking)"),
    ] {
        lines.push(Line::from(vec![
            Span::styled(
                format!("  {keys:<16}"),
                Style::new().add_modifier(Modifier::BOLD),
            ),
            Span::raw(what),
        ]));
    }
    lines
}

fn draw_help(app: &App, frame: &mut Frame, area: Rect, scroll: u16) {
    let lines = help_lines(app);
    let r = popup(area, 78, area.height.saturating_sub(2));
    frame.render_widget(Clear, r);
    let max_scroll = (lines.len() as u16).saturating_sub(r.height.saturating_sub(2));
    let b = Block::default()
        .borders(Borders::ALL)
        .title(" Keys (j/k scroll, any other key closes) ")
        .border_style(app.look.focus());
    frame.render_widget(
        Paragraph::new(lines)
            .block(b)
            .scroll((scroll.min(max_scroll), 0)),
        r,
    );
}
