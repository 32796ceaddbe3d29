//! The editor's model and its pure update function.
//!
//! [`update`] takes the state and one [`Msg`] (a key, or the outcome of a file operation) and
//! returns the [`Effect`]s the event loop must carry out (save, export, quit). It does no I/O,
//! so every action is tested without a terminal or a file system.

use std::path::{Path, PathBuf};

use ratatui::crossterm::event::KeyCode;

use super::files::DiskStamp;
use super::keymap::{Action, Context, Key, Keymap, Lookup};
use super::theme::Look;
use crate::fitted::FittedHull;
use crate::hull::{Hull, Station};
use crate::hydro::{Hydrostatics, hydrostatics};
use crate::spline::Vec2;
use crate::spline::fit::ControlPoints;
use crate::spline::fit::bbox_diagonal;

/// Which list of the offset table has the cursor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Pane {
    /// The station list (name, x, points).
    Stations,
    /// The selected station's points (y, z, knuckle).
    #[default]
    Points,
}

/// What the centre of the screen shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CentreView {
    /// The selected station: points, fitted curve, control polygon.
    #[default]
    Section,
    /// Every section at once.
    BodyPlan,
    /// The selected station's curvature against girth length.
    Curvature,
}

/// The cursor: selected station, point row and the column in each list.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Selection {
    /// Selected station index.
    pub station: usize,
    /// Selected point index in the station.
    pub point: usize,
    /// Column in the station list: 0 name, 1 x.
    pub station_col: usize,
    /// Column in the point list: 0 y, 1 z.
    pub point_col: usize,
    /// Selected control point (control-point mode), over all pieces.
    pub control: usize,
}

/// A cell being edited.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cell {
    /// A station's name.
    StationName(usize),
    /// A station's x.
    StationX(usize),
    /// y of (station, point).
    PointY(usize, usize),
    /// z of (station, point).
    PointZ(usize, usize),
}

/// What the export dialog writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExportKind {
    /// The lofted, closed hull mesh as binary STL.
    MeshStl,
    /// The lofted, closed hull mesh as Wavefront OBJ.
    MeshObj,
    /// The body plan drawing as SVG.
    BodyPlanSvg,
    /// The body plan for CAD as DXF (exact splines).
    BodyPlanDxf,
}

impl ExportKind {
    /// Every kind, in the order of the dialog (key 1, 2, ...).
    pub const ALL: &'static [ExportKind] = &[
        ExportKind::MeshStl,
        ExportKind::MeshObj,
        ExportKind::BodyPlanSvg,
        ExportKind::BodyPlanDxf,
    ];

    /// What the dialog calls it.
    pub fn label(self) -> &'static str {
        match self {
            ExportKind::MeshStl => "mesh STL",
            ExportKind::MeshObj => "mesh OBJ",
            ExportKind::BodyPlanSvg => "body plan SVG",
            ExportKind::BodyPlanDxf => "body plan DXF",
        }
    }

    /// The file extension of its default name.
    pub fn extension(self) -> &'static str {
        match self {
            ExportKind::MeshStl => "stl",
            ExportKind::MeshObj => "obj",
            ExportKind::BodyPlanSvg => "svg",
            ExportKind::BodyPlanDxf => "dxf",
        }
    }
}

/// What a one-line prompt asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PromptKind {
    /// The x of a new station.
    AddStation,
    /// A file name to save to.
    SaveAs,
    /// The file to export to.
    ExportPath(ExportKind),
}

/// A yes/no question.
#[derive(Debug, Clone, PartialEq)]
pub enum Confirm {
    /// Quit and lose the unsaved changes?
    QuitUnsaved,
    /// Overwrite a file that exists (save as) or that changed on disk since it was read?
    Overwrite {
        /// The file.
        path: PathBuf,
        /// Why we ask: it exists, or it changed on disk.
        changed_on_disk: bool,
    },
    /// Restore the autosaved work found beside the file?
    Recover(Box<Hull>),
    /// Overwrite an existing file with an export?
    ExportOverwrite {
        /// What is exported.
        kind: ExportKind,
        /// The file.
        path: PathBuf,
    },
}

/// The input mode.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Mode {
    /// Moving around the offset table.
    #[default]
    Table,
    /// Control-point mode for the selected station.
    Control,
    /// Typing a value into a cell.
    Edit {
        /// The cell.
        cell: Cell,
        /// The text so far.
        buffer: String,
    },
    /// The `:` command line.
    Command(String),
    /// A one-line prompt.
    Prompt {
        /// What it asks for.
        kind: PromptKind,
        /// The text so far.
        buffer: String,
    },
    /// A yes/no question.
    Confirm(Confirm),
    /// The export dialog: which drawing or mesh to write.
    ExportMenu,
}

impl Mode {
    /// The name shown in the status line.
    pub fn label(&self) -> &'static str {
        match self {
            Mode::Table => "TABLE",
            Mode::Control => "CONTROL",
            Mode::Edit { .. } => "EDIT",
            Mode::Command(_) => "COMMAND",
            Mode::Prompt { .. } => "PROMPT",
            Mode::Confirm(_) => "CONFIRM",
            Mode::ExportMenu => "EXPORT",
        }
    }
}

/// The kind of the last message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusKind {
    /// Something done.
    Info,
    /// Something refused or failed.
    Error,
}

/// The last message of the status line.
#[derive(Debug, Clone, PartialEq)]
pub struct Status {
    /// Info or error.
    pub kind: StatusKind,
    /// The text.
    pub text: String,
}

/// An input to [`update`].
#[derive(Debug, Clone, PartialEq)]
pub enum Msg {
    /// A key press.
    Key(Key),
    /// The event loop saved the hull to `path`; `text` is what was written.
    Saved {
        /// The file.
        path: PathBuf,
        /// The file's text as written (kept to preserve its comments at the next save).
        text: String,
        /// The file's state on disk after the save.
        stamp: DiskStamp,
        /// Why the saved hull would not load yet (it fails the hull file's checks), if so.
        problem: Option<String>,
    },
    /// The event loop did not save: the file exists or changed on disk. Ask first.
    SaveBlocked {
        /// The file.
        path: PathBuf,
        /// True when it is the open file and it changed since it was read.
        changed_on_disk: bool,
    },
    /// The save failed.
    SaveFailed(String),
    /// The event loop wrote an export.
    Exported {
        /// What was written.
        kind: ExportKind,
        /// The file.
        path: PathBuf,
    },
    /// The export file exists: ask before overwriting it.
    ExportBlocked {
        /// What was to be written.
        kind: ExportKind,
        /// The file.
        path: PathBuf,
    },
    /// The export failed.
    ExportFailed(String),
}

/// Work for the event loop.
#[derive(Debug, Clone, PartialEq)]
pub enum Effect {
    /// Save the hull to `path`; with `force` even when it exists or changed on disk.
    Save {
        /// The file.
        path: PathBuf,
        /// Skip the overwrite checks.
        force: bool,
    },
    /// Write an export; with `force` even over an existing file.
    Export {
        /// What to write.
        kind: ExportKind,
        /// The file.
        path: PathBuf,
        /// Overwrite without asking.
        force: bool,
    },
    /// Delete the autosave (recovery) file.
    DiscardRecovery,
    /// Leave the editor (the event loop removes the recovery file).
    Quit,
}

#[derive(Debug, Clone)]
struct Snapshot {
    hull: Hull,
    sel: Selection,
    revision: u64,
}

/// The whole editor state.
#[derive(Debug, Clone)]
pub struct App {
    /// The hull being edited.
    pub hull: Hull,
    /// Its fits, kept in step with `hull` after every edit.
    pub fitted: FittedHull,
    /// Hydrostatics at the design draft, kept in step with the fits (None without a design
    /// draft; the error when they cannot be computed, e.g. a station that does not fit).
    pub hydro: Option<Result<Hydrostatics, String>>,
    /// The file it came from / is saved to.
    pub file: Option<PathBuf>,
    /// The file's text as last read or written (its comments are kept at save).
    pub original_text: Option<String>,
    /// The file's state on disk when last read or written (to warn about outside changes).
    pub disk: Option<DiskStamp>,
    /// The cursor.
    pub sel: Selection,
    /// Which list has the cursor.
    pub pane: Pane,
    /// The input mode.
    pub mode: Mode,
    /// What the centre shows.
    pub view: CentreView,
    /// The help overlay is open (with its scroll offset).
    pub help: Option<u16>,
    /// The last message.
    pub status: Option<Status>,
    /// The key bindings.
    pub keymap: Keymap,
    /// Marker and colours.
    pub look: Look,
    /// Set when the editor should close.
    pub quit: bool,
    /// Identifies the hull's current content (changes with every edit, restored by undo).
    pub revision: u64,
    saved_revision: u64,
    next_revision: u64,
    undo: Vec<Snapshot>,
    redo: Vec<Snapshot>,
    pending: Vec<Key>,
    quit_after_save: bool,
    /// The column an edit started from before Tab moved right: Enter returns there.
    tab_return: Option<usize>,
}

impl App {
    /// An editor on `hull`, as read from `file` (None: a new hull), on the middle station.
    pub fn new(hull: Hull, file: Option<PathBuf>, keymap: Keymap) -> App {
        let fitted = FittedHull::new(&hull);
        let hydro = design_hydrostatics(&hull, &fitted);
        // Start amidships, where the section is most telling.
        let sel = Selection {
            station: hull.stations.len() / 2,
            ..Selection::default()
        };
        App {
            hull,
            fitted,
            hydro,
            file,
            original_text: None,
            disk: None,
            sel,
            pane: Pane::default(),
            mode: Mode::Table,
            view: CentreView::Section,
            help: None,
            status: None,
            keymap,
            look: Look::default(),
            quit: false,
            revision: 0,
            saved_revision: 0,
            next_revision: 1,
            undo: Vec::new(),
            redo: Vec::new(),
            pending: Vec::new(),
            quit_after_save: false,
            tab_return: None,
        }
    }

    /// True when the hull differs from the file (or, for a new hull, from the empty start).
    pub fn dirty(&self) -> bool {
        self.revision != self.saved_revision
    }

    /// Number of undo steps available.
    pub fn undo_depth(&self) -> usize {
        self.undo.len()
    }

    /// Asks, at start, whether to restore the autosaved `hull` found beside the file.
    pub fn offer_recovery(&mut self, hull: Hull) {
        self.mode = Mode::Confirm(Confirm::Recover(Box::new(hull)));
    }

    /// The keys typed so far of an unfinished sequence (e.g. the first `d` of `dd`).
    pub fn pending_keys(&self) -> &[Key] {
        &self.pending
    }

    /// Shows an informative message in the status line.
    pub fn set_status_info(&mut self, text: impl Into<String>) {
        self.info(text);
    }

    /// Shows an error in the status line.
    pub fn set_status_error(&mut self, text: impl Into<String>) {
        self.error(text);
    }

    fn info(&mut self, text: impl Into<String>) {
        self.status = Some(Status {
            kind: StatusKind::Info,
            text: text.into(),
        });
    }

    fn error(&mut self, text: impl Into<String>) {
        self.status = Some(Status {
            kind: StatusKind::Error,
            text: text.into(),
        });
    }

    /// The selected station, if any.
    pub fn station(&self) -> Option<&Station> {
        self.hull.stations.get(self.sel.station)
    }

    /// The selected station's control points as the editor shows them: the hand-set ones, or
    /// those of the fit (all pieces, keel to deck), with the count per piece.
    pub fn control_points(&self) -> Option<(Vec<Vec2>, Vec<usize>)> {
        let st = self.station()?;
        if let Some(c) = &st.control {
            let pieces = st.control_pieces.clone().unwrap_or_else(|| vec![c.len()]);
            return Some((c.clone(), pieces));
        }
        let fit = self
            .fitted
            .stations
            .get(self.sel.station)?
            .result
            .as_ref()
            .ok()?;
        let pieces = fit.section.pieces();
        let counts = pieces.iter().map(|p| p.control().len()).collect();
        let all = pieces
            .iter()
            .flat_map(|p| p.control().iter().copied())
            .collect();
        Some((all, counts))
    }

    /// A display length for the selected station: its points' bounding-box diagonal (the
    /// hull's, for an empty station), so steps scale with the geometry.
    fn station_size(&self) -> f64 {
        let own = self.station().map_or(0.0, |s| bbox_diagonal(&s.points));
        if own > 0.0 {
            return own;
        }
        let all: Vec<Vec2> = self
            .hull
            .stations
            .iter()
            .flat_map(|s| s.points.iter().copied())
            .collect();
        let d = bbox_diagonal(&all);
        if d > 0.0 { d } else { 1.0 }
    }

    fn clamp_selection(&mut self) {
        let n = self.hull.stations.len();
        self.sel.station = self.sel.station.min(n.saturating_sub(1));
        let np = self.station().map_or(0, |s| s.points.len());
        self.sel.point = self.sel.point.min(np.saturating_sub(1));
        let nc = self.control_points().map_or(0, |(c, _)| c.len());
        self.sel.control = self.sel.control.min(nc.saturating_sub(1));
    }

    /// Applies an edit to a copy of the hull; on success the copy replaces the hull (the old
    /// one goes on the undo stack) and the changed stations are refitted.
    fn edit(
        &mut self,
        f: impl FnOnce(&mut Hull, &mut Selection) -> Result<String, String>,
    ) -> bool {
        let mut hull = self.hull.clone();
        let mut sel = self.sel;
        match f(&mut hull, &mut sel) {
            Ok(message) => {
                let old = std::mem::replace(&mut self.hull, hull);
                self.undo.push(Snapshot {
                    hull: old,
                    sel: self.sel,
                    revision: self.revision,
                });
                self.redo.clear();
                self.revision = self.next_revision;
                self.next_revision += 1;
                self.sel = sel;
                let old = &self.undo.last().expect("just pushed").hull;
                sync_fits(&mut self.fitted, old, &self.hull);
                self.hydro = design_hydrostatics(&self.hull, &self.fitted);
                self.clamp_selection();
                let note = self.fit_note();
                self.info(format!("{message}{note}"));
                true
            }
            Err(message) => {
                self.error(message);
                false
            }
        }
    }

    /// ", rms 1.2e-5" after an edit, or the fit failure of the selected station.
    fn fit_note(&self) -> String {
        match self
            .fitted
            .stations
            .get(self.sel.station)
            .map(|s| &s.result)
        {
            Some(Ok(fit)) => format!(" (rms {:.3e}, area {:.6})", fit.rms, fit.area),
            Some(Err(e)) => format!(" (fit failed: {e})"),
            None => String::new(),
        }
    }

    fn restore(&mut self, from_undo: bool) {
        let (from, to) = if from_undo {
            (&mut self.undo, &mut self.redo)
        } else {
            (&mut self.redo, &mut self.undo)
        };
        let Some(snap) = from.pop() else {
            let what = if from_undo { "undo" } else { "redo" };
            self.error(format!("nothing to {what}"));
            return;
        };
        let current = Snapshot {
            hull: std::mem::replace(&mut self.hull, snap.hull),
            sel: self.sel,
            revision: self.revision,
        };
        sync_fits(&mut self.fitted, &current.hull, &self.hull);
        self.hydro = design_hydrostatics(&self.hull, &self.fitted);
        to.push(current);
        self.sel = snap.sel;
        self.revision = snap.revision;
        self.clamp_selection();
        let left = if from_undo {
            self.undo.len()
        } else {
            self.redo.len()
        };
        let what = if from_undo { "undone" } else { "redone" };
        self.info(format!("{what} ({left} more)"));
    }
}

/// The hydrostatics at the hull's design draft, if it has one.
fn design_hydrostatics(hull: &Hull, fitted: &FittedHull) -> Option<Result<Hydrostatics, String>> {
    let draft = hull.design.draft?;
    Some(hydrostatics(hull, fitted, draft).map_err(|e| e.to_string()))
}

/// Refits the stations that differ between `old` and `new` (everything when the station
/// count or the hull-wide fit settings changed).
fn sync_fits(fitted: &mut FittedHull, old: &Hull, new: &Hull) {
    if old.stations.len() != new.stations.len()
        || old.fit != new.fit
        || fitted.stations.len() != new.stations.len()
    {
        fitted.rebuild(new);
        return;
    }
    for (i, (a, b)) in old.stations.iter().zip(&new.stations).enumerate() {
        if a != b {
            fitted.refit(new, i);
        }
    }
}

/// Handles one message; returns the work for the event loop.
pub fn update(app: &mut App, msg: Msg) -> Vec<Effect> {
    match msg {
        Msg::Key(key) => on_key(app, key),
        Msg::Saved {
            path,
            text,
            stamp,
            problem,
        } => {
            match problem {
                None => app.info(format!("saved {}", path.display())),
                Some(p) => app.error(format!(
                    "saved {}, but it will not open until this is fixed: {p}",
                    path.display()
                )),
            }
            app.file = Some(path);
            app.original_text = Some(text);
            app.disk = Some(stamp);
            app.saved_revision = app.revision;
            if std::mem::take(&mut app.quit_after_save) {
                app.quit = true;
                return vec![Effect::Quit];
            }
            Vec::new()
        }
        Msg::SaveBlocked {
            path,
            changed_on_disk,
        } => {
            app.mode = Mode::Confirm(Confirm::Overwrite {
                path,
                changed_on_disk,
            });
            Vec::new()
        }
        Msg::SaveFailed(message) => {
            app.quit_after_save = false;
            app.error(format!("not saved: {message}"));
            Vec::new()
        }
        Msg::Exported { kind, path } => {
            app.info(format!("{} written to {}", kind.label(), path.display()));
            Vec::new()
        }
        Msg::ExportBlocked { kind, path } => {
            app.mode = Mode::Confirm(Confirm::ExportOverwrite { kind, path });
            Vec::new()
        }
        Msg::ExportFailed(message) => {
            app.error(format!("not exported: {message}"));
            Vec::new()
        }
    }
}

fn on_key(app: &mut App, key: Key) -> Vec<Effect> {
    if app.help.is_some() {
        help_key(app, key);
        return Vec::new();
    }
    match app.mode.clone() {
        Mode::Table => command_key(app, key, Context::Table),
        Mode::Control => command_key(app, key, Context::Control),
        Mode::Edit { cell, buffer } => {
            edit_key(app, key, cell, buffer);
            Vec::new()
        }
        Mode::Command(buffer) => line_key(app, key, buffer, None),
        Mode::Prompt { kind, buffer } => line_key(app, key, buffer, Some(kind)),
        Mode::Confirm(question) => confirm_key(app, key, question),
        Mode::ExportMenu => {
            export_menu_key(app, key);
            Vec::new()
        }
    }
}

fn help_key(app: &mut App, key: Key) {
    let scroll = app.help.unwrap_or(0);
    app.help = match key.code {
        KeyCode::Down | KeyCode::Char('j') => Some(scroll.saturating_add(1)),
        KeyCode::Up | KeyCode::Char('k') => Some(scroll.saturating_sub(1)),
        KeyCode::PageDown | KeyCode::Char(' ') => Some(scroll.saturating_add(10)),
        KeyCode::PageUp => Some(scroll.saturating_sub(10)),
        KeyCode::Home => Some(0),
        _ => None,
    };
}

fn is_number_start(key: Key) -> bool {
    key.typed_char()
        .is_some_and(|c| c.is_ascii_digit() || c == '-' || c == '.')
}

fn command_key(app: &mut App, key: Key, ctx: Context) -> Vec<Effect> {
    let mut keys = std::mem::take(&mut app.pending);
    keys.push(key);
    match app.keymap.lookup(ctx, &keys) {
        Lookup::Action(action) => {
            app.tab_return = None;
            run_action(app, action)
        }
        Lookup::Pending => {
            app.pending = keys;
            Vec::new()
        }
        Lookup::None if keys.len() > 1 => {
            // An unfinished sequence followed by another key: drop the prefix, try the key.
            command_key(app, key, ctx)
        }
        Lookup::None => {
            if ctx == Context::Table && is_number_start(key) {
                let first = key.typed_char().map(String::from).unwrap_or_default();
                start_edit(app, Some(first));
            } else if key.code != KeyCode::Esc {
                app.error(format!(
                    "{key}: no such key here ({} for help)",
                    app.keymap.first_key(Action::Help)
                ));
            }
            Vec::new()
        }
    }
}

fn point_count(app: &App) -> usize {
    app.station().map_or(0, |s| s.points.len())
}

fn move_rows(app: &mut App, delta: isize) {
    let rows = match app.pane {
        Pane::Stations => app.hull.stations.len(),
        Pane::Points => point_count(app),
    };
    if rows == 0 {
        return;
    }
    let cur = match app.pane {
        Pane::Stations => app.sel.station,
        Pane::Points => app.sel.point,
    };
    let new = cur.saturating_add_signed(delta).min(rows - 1);
    match app.pane {
        Pane::Stations => select_station(app, new),
        Pane::Points => app.sel.point = new,
    }
}

fn select_station(app: &mut App, index: usize) {
    if index != app.sel.station {
        app.sel.control = 0;
    }
    app.sel.station = index;
    app.clamp_selection();
}

fn run_action(app: &mut App, action: Action) -> Vec<Effect> {
    use Action as A;
    let n = app.hull.stations.len();
    match action {
        A::Help => app.help = Some(0),
        A::Quit => return request_quit(app),
        A::Save => return request_save(app, None),
        A::Command => app.mode = Mode::Command(String::new()),
        A::Undo => app.restore(true),
        A::Redo => app.restore(false),
        A::PrevStation => select_station(app, app.sel.station.saturating_sub(1)),
        A::NextStation => select_station(app, (app.sel.station + 1).min(n.saturating_sub(1))),
        A::BodyPlan => toggle_view(app, CentreView::BodyPlan),
        A::Curvature => toggle_view(app, CentreView::Curvature),
        A::Export => app.mode = Mode::ExportMenu,
        A::Refit => refit(app),
        A::MoreSmoothing => change_smoothing(app, 10.0),
        A::LessSmoothing => change_smoothing(app, 0.1),
        A::CycleParam => cycle_param(app),
        A::Up => move_rows(app, -1),
        A::Down => move_rows(app, 1),
        A::Top => move_rows(app, isize::MIN / 2),
        A::Bottom => move_rows(app, isize::MAX / 2),
        A::Left | A::Right => {
            let col = if action == A::Left { 0 } else { 1 };
            match app.pane {
                Pane::Stations => app.sel.station_col = col,
                Pane::Points => app.sel.point_col = col,
            }
        }
        A::SwitchPane => {
            app.pane = match app.pane {
                Pane::Stations => Pane::Points,
                Pane::Points => Pane::Stations,
            }
        }
        A::Edit => start_edit(app, None),
        A::InsertBelow => insert(app, true),
        A::InsertAbove => insert(app, false),
        A::Delete => delete(app),
        A::AddStation => {
            app.mode = Mode::Prompt {
                kind: PromptKind::AddStation,
                buffer: String::new(),
            }
        }
        A::ToggleKnuckle => toggle_knuckle(app),
        A::ControlMode => enter_control(app),
        A::LeaveControl => {
            app.mode = Mode::Table;
            app.info("offset table");
        }
        A::NextControl | A::PrevControl => {
            let nc = app.control_points().map_or(0, |(c, _)| c.len());
            if nc > 0 {
                app.sel.control = if action == A::NextControl {
                    (app.sel.control + 1) % nc
                } else {
                    (app.sel.control + nc - 1) % nc
                };
            }
        }
        A::MoveLeft => move_control(app, [-1.0, 0.0]),
        A::MoveRight => move_control(app, [1.0, 0.0]),
        A::MoveUp => move_control(app, [0.0, 1.0]),
        A::MoveDown => move_control(app, [0.0, -1.0]),
        A::MoveLeftBig => move_control(app, [-10.0, 0.0]),
        A::MoveRightBig => move_control(app, [10.0, 0.0]),
        A::MoveUpBig => move_control(app, [0.0, 10.0]),
        A::MoveDownBig => move_control(app, [0.0, -10.0]),
        A::MoreControl => change_control_count(app, 1),
        A::FewerControl => change_control_count(app, -1),
    }
    Vec::new()
}

fn toggle_view(app: &mut App, view: CentreView) {
    app.view = if app.view == view {
        CentreView::Section
    } else {
        view
    };
}

fn request_quit(app: &mut App) -> Vec<Effect> {
    if app.dirty() {
        app.mode = Mode::Confirm(Confirm::QuitUnsaved);
        Vec::new()
    } else {
        app.quit = true;
        vec![Effect::Quit]
    }
}

fn request_save(app: &mut App, path: Option<PathBuf>) -> Vec<Effect> {
    match path.or_else(|| app.file.clone()) {
        Some(path) => vec![Effect::Save { path, force: false }],
        None => {
            app.mode = Mode::Prompt {
                kind: PromptKind::SaveAs,
                buffer: String::new(),
            };
            Vec::new()
        }
    }
}

/// The text of a cell as the table shows it and as editing starts from.
pub fn cell_text(hull: &Hull, cell: Cell) -> String {
    let st = |i: usize| hull.stations.get(i);
    let pt = |i: usize, j: usize| st(i).and_then(|s| s.points.get(j)).copied();
    match cell {
        Cell::StationName(i) => hull.station_name(i),
        Cell::StationX(i) => st(i).map(|s| format_number(s.x)).unwrap_or_default(),
        Cell::PointY(i, j) => pt(i, j).map(|p| format_number(p[0])).unwrap_or_default(),
        Cell::PointZ(i, j) => pt(i, j).map(|p| format_number(p[1])).unwrap_or_default(),
    }
}

/// The shortest text that reads back as the same number.
pub fn format_number(v: f64) -> String {
    format!("{v}")
}

fn current_cell(app: &App) -> Option<Cell> {
    let s = app.sel.station;
    app.station()?;
    match app.pane {
        Pane::Stations => Some(if app.sel.station_col == 0 {
            Cell::StationName(s)
        } else {
            Cell::StationX(s)
        }),
        Pane::Points => {
            if app.sel.point >= point_count(app) {
                return None;
            }
            Some(if app.sel.point_col == 0 {
                Cell::PointY(s, app.sel.point)
            } else {
                Cell::PointZ(s, app.sel.point)
            })
        }
    }
}

fn start_edit(app: &mut App, first: Option<String>) {
    let Some(cell) = current_cell(app) else {
        let hint = if app.hull.stations.is_empty() {
            format!(
                "no stations yet: {} adds one",
                app.keymap.first_key(Action::AddStation)
            )
        } else {
            format!(
                "no points: {} inserts one",
                app.keymap.first_key(Action::InsertBelow)
            )
        };
        app.error(hint);
        return;
    };
    let buffer = first.unwrap_or_else(|| cell_text(&app.hull, cell));
    app.mode = Mode::Edit { cell, buffer };
}

fn parse_value(text: &str) -> Result<f64, String> {
    let t = text.trim();
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(format!("`{t}` is not a number")),
    }
}

fn edit_key(app: &mut App, key: Key, cell: Cell, mut buffer: String) {
    // A newline in pasted text arrives as Ctrl-J in raw mode: treat it as Enter, so that a
    // column (or tab-separated rows) copied from a spreadsheet can be pasted.
    let key = if key.ctrl && key.code == KeyCode::Char('j') {
        Key::plain(KeyCode::Enter)
    } else {
        key
    };
    match key.code {
        KeyCode::Esc => {
            app.mode = Mode::Table;
            app.info("edit cancelled");
        }
        KeyCode::Enter | KeyCode::Tab => {
            if commit(app, cell, &buffer) {
                app.mode = Mode::Table;
                let col = match app.pane {
                    Pane::Stations => &mut app.sel.station_col,
                    Pane::Points => &mut app.sel.point_col,
                };
                if key.code == KeyCode::Tab {
                    // Spreadsheet style: y Tab z Enter goes on with y of the next row.
                    app.tab_return.get_or_insert(*col);
                    *col = 1;
                } else {
                    if let Some(c) = app.tab_return.take() {
                        *col = c;
                    }
                    run_action(app, Action::Down);
                }
            }
        }
        KeyCode::Backspace => {
            buffer.pop();
            app.mode = Mode::Edit { cell, buffer };
        }
        KeyCode::Char('u') if key.ctrl => {
            app.mode = Mode::Edit {
                cell,
                buffer: String::new(),
            };
        }
        _ => {
            if let Some(c) = key.typed_char() {
                buffer.push(c);
                app.mode = Mode::Edit { cell, buffer };
            }
        }
    }
}

/// Writes an edited cell into the hull. Returns false (staying in the editor) when the
/// value is refused.
fn commit(app: &mut App, cell: Cell, text: &str) -> bool {
    if text == cell_text(&app.hull, cell) {
        return true;
    }
    if let Cell::StationName(i) = cell {
        let name = text.trim().to_string();
        return app.edit(|hull, _| {
            let st = hull.stations.get_mut(i).ok_or("no such station")?;
            st.name = (!name.is_empty()).then(|| name.clone());
            Ok(format!("station {i} renamed {}", hull.station_name(i)))
        });
    }
    let value = match parse_value(text) {
        Ok(v) => v,
        Err(e) => {
            app.error(e);
            return false;
        }
    };
    app.edit(|hull, sel| match cell {
        Cell::StationX(i) => set_station_x(hull, sel, i, value),
        Cell::PointY(i, j) | Cell::PointZ(i, j) => {
            let axis = usize::from(matches!(cell, Cell::PointZ(..)));
            if axis == 0 && value < 0.0 {
                return Err(format!(
                    "y = {value}: half-breadths are ≥ 0 (y is measured from the centreline)"
                ));
            }
            let name = hull.station_name(i);
            let p = hull
                .stations
                .get_mut(i)
                .and_then(|s| s.points.get_mut(j))
                .ok_or("no such point")?;
            p[axis] = value;
            Ok(format!("{name} {}[{j}] = {value}", ["y", "z"][axis]))
        }
        Cell::StationName(_) => Err("names are not numbers".to_string()),
    })
}

/// Sets a station's x and moves it to its place in x order; the selection follows it.
fn set_station_x(hull: &mut Hull, sel: &mut Selection, i: usize, x: f64) -> Result<String, String> {
    if let Some((j, _)) = hull
        .stations
        .iter()
        .enumerate()
        .find(|(j, s)| *j != i && s.x == x)
    {
        return Err(format!("{} is already at x = {x}", hull.station_name(j)));
    }
    let name = hull.station_name(i);
    let mut st = hull.stations.remove(i);
    // Keep the displayed name when the default one would change with the index.
    if st.name.is_none() {
        st.name = Some(name.clone());
    }
    st.x = x;
    let at = hull.stations.partition_point(|s| s.x < x);
    hull.stations.insert(at, st);
    sel.station = at;
    let moved = if at != i {
        format!(", now station {at} of {}", hull.stations.len())
    } else {
        String::new()
    };
    Ok(format!("{name} x = {x}{moved}"))
}

fn line_key(app: &mut App, key: Key, mut buffer: String, kind: Option<PromptKind>) -> Vec<Effect> {
    let keep = |buffer: String| match kind {
        Some(kind) => Mode::Prompt { kind, buffer },
        None => Mode::Command(buffer),
    };
    match key.code {
        KeyCode::Esc => {
            app.mode = Mode::Table;
            return Vec::new();
        }
        KeyCode::Backspace => {
            if buffer.pop().is_none() && kind.is_none() {
                app.mode = Mode::Table;
            } else {
                app.mode = keep(buffer);
            }
            return Vec::new();
        }
        KeyCode::Enter => {}
        _ => {
            if let Some(c) = key.typed_char() {
                buffer.push(c);
            }
            app.mode = keep(buffer);
            return Vec::new();
        }
    }
    app.mode = Mode::Table;
    match kind {
        None => run_command(app, buffer.trim()),
        Some(PromptKind::SaveAs) => {
            if buffer.trim().is_empty() {
                app.error("not saved: no file name given");
                return Vec::new();
            }
            request_save(app, Some(PathBuf::from(buffer.trim())))
        }
        Some(PromptKind::ExportPath(kind)) => {
            let path = buffer.trim();
            if path.is_empty() {
                app.error("not exported: no file name given");
                return Vec::new();
            }
            vec![Effect::Export {
                kind,
                path: PathBuf::from(path),
                force: false,
            }]
        }
        Some(PromptKind::AddStation) => {
            match parse_value(&buffer) {
                Ok(x) => add_station(app, x),
                Err(e) => app.error(format!("no station added: {e}")),
            }
            Vec::new()
        }
    }
}

fn run_command(app: &mut App, line: &str) -> Vec<Effect> {
    let (cmd, arg) = match line.split_once(char::is_whitespace) {
        Some((c, a)) => (c, Some(a.trim()).filter(|a| !a.is_empty())),
        None => (line, None),
    };
    let path = arg.map(PathBuf::from);
    match cmd {
        "w" | "write" => request_save(app, path),
        "wq" | "x" => {
            let effects = request_save(app, path);
            app.quit_after_save = !effects.is_empty() || matches!(app.mode, Mode::Prompt { .. });
            effects
        }
        "q" | "quit" => request_quit(app),
        "q!" | "quit!" => {
            app.quit = true;
            vec![Effect::Quit]
        }
        "" => Vec::new(),
        other => {
            app.error(format!(
                ":{other}: unknown command (:w [FILE], :wq, :q, :q!)"
            ));
            Vec::new()
        }
    }
}

fn confirm_key(app: &mut App, key: Key, question: Confirm) -> Vec<Effect> {
    let answer = match key.typed_char() {
        Some('y' | 'Y') => true,
        Some('n' | 'N') => false,
        _ if key.code == KeyCode::Esc => false,
        _ => return Vec::new(),
    };
    app.mode = Mode::Table;
    match (question, answer) {
        (Confirm::QuitUnsaved, true) => {
            app.quit = true;
            vec![Effect::Quit]
        }
        (Confirm::QuitUnsaved, false) => {
            app.info("not quitting");
            Vec::new()
        }
        (Confirm::Overwrite { path, .. }, true) => vec![Effect::Save { path, force: true }],
        (Confirm::Overwrite { path, .. }, false) => {
            app.quit_after_save = false;
            app.info(format!("not saved to {}", path.display()));
            Vec::new()
        }
        (Confirm::Recover(hull), true) => {
            let stations = hull.stations.len();
            app.edit(move |h, _| {
                *h = *hull;
                Ok(format!(
                    "recovered the autosaved work ({stations} stations; u undoes)"
                ))
            });
            Vec::new()
        }
        (Confirm::ExportOverwrite { kind, path }, true) => vec![Effect::Export {
            kind,
            path,
            force: true,
        }],
        (Confirm::ExportOverwrite { path, .. }, false) => {
            app.info(format!("not exported: {} kept", path.display()));
            Vec::new()
        }
        (Confirm::Recover(_), false) => {
            app.info("autosaved work discarded");
            vec![Effect::DiscardRecovery]
        }
    }
}

/// The default file for an export: the hull file's name with the kind's extension, beside
/// it (`ships/wigley.toml` → `ships/wigley.svg`); `hull.svg` for a new hull.
pub fn default_export_path(file: Option<&Path>, kind: ExportKind) -> PathBuf {
    match file {
        Some(f) => f.with_extension(kind.extension()),
        None => PathBuf::from(format!("hull.{}", kind.extension())),
    }
}

fn export_menu_key(app: &mut App, key: Key) {
    if key.code == KeyCode::Esc {
        app.mode = Mode::Table;
        app.info("export cancelled");
        return;
    }
    let chosen = key
        .typed_char()
        .and_then(|c| c.to_digit(10))
        .and_then(|d| usize::try_from(d).ok()?.checked_sub(1))
        .and_then(|i| ExportKind::ALL.get(i).copied());
    match chosen {
        Some(kind) => {
            let path = default_export_path(app.file.as_deref(), kind);
            app.mode = Mode::Prompt {
                kind: PromptKind::ExportPath(kind),
                buffer: path.display().to_string(),
            };
        }
        None => app.error(format!(
            "export: press 1 to {} (Esc cancels)",
            ExportKind::ALL.len()
        )),
    }
}

/// The point to insert beside point `j` of `points` (below when `below`): halfway to the
/// neighbour, or one step further along the girth at an end.
fn new_point(points: &[Vec2], j: usize, below: bool) -> Vec2 {
    let Some(&p) = points.get(j) else {
        return [0.0, 0.0];
    };
    let neighbour = if below {
        points.get(j + 1)
    } else {
        j.checked_sub(1).and_then(|k| points.get(k))
    };
    match neighbour {
        Some(q) => [(p[0] + q[0]) / 2.0, (p[1] + q[1]) / 2.0],
        None => {
            let other = if below {
                j.checked_sub(1).and_then(|k| points.get(k))
            } else {
                points.get(j + 1)
            };
            match other {
                Some(o) => [(2.0 * p[0] - o[0]).max(0.0), 2.0 * p[1] - o[1]],
                None => p,
            }
        }
    }
}

fn insert(app: &mut App, below: bool) {
    if app.pane == Pane::Stations {
        app.mode = Mode::Prompt {
            kind: PromptKind::AddStation,
            buffer: String::new(),
        };
        return;
    }
    if app.hull.stations.is_empty() {
        app.error(format!(
            "no stations yet: {} adds one",
            app.keymap.first_key(Action::AddStation)
        ));
        return;
    }
    let i = app.sel.station;
    app.edit(|hull, sel| {
        let name = hull.station_name(i);
        let st = hull.stations.get_mut(i).ok_or("no such station")?;
        let j = sel.point;
        let at = if st.points.is_empty() {
            0
        } else if below {
            j + 1
        } else {
            j
        };
        let p = new_point(&st.points, j, below);
        st.points.insert(at, p);
        for k in &mut st.knuckles {
            if *k >= at {
                *k += 1;
            }
        }
        sel.point = at;
        Ok(format!("{name}: point {at} inserted"))
    });
}

fn delete(app: &mut App) {
    let i = app.sel.station;
    if app.station().is_none() {
        app.error("nothing to delete");
        return;
    }
    match app.pane {
        Pane::Stations => {
            app.edit(|hull, sel| {
                let name = hull.station_name(i);
                freeze_names(hull, i + 1);
                hull.stations.remove(i);
                sel.station = i.min(hull.stations.len().saturating_sub(1));
                sel.control = 0;
                Ok(format!("station {name} deleted"))
            });
        }
        Pane::Points => {
            if point_count(app) == 0 {
                app.error("no point to delete");
                return;
            }
            app.edit(|hull, sel| {
                let name = hull.station_name(i);
                let st = hull.stations.get_mut(i).ok_or("no such station")?;
                let j = sel.point.min(st.points.len() - 1);
                st.points.remove(j);
                st.knuckles.retain(|&k| k != j);
                for k in &mut st.knuckles {
                    if *k > j {
                        *k -= 1;
                    }
                }
                // A knuckle can only sit at an interior point.
                let last = st.points.len().saturating_sub(1);
                st.knuckles.retain(|&k| k > 0 && k < last);
                Ok(format!("{name}: point {j} deleted"))
            });
        }
    }
}

/// Points for a new station at x: interpolated between the neighbours when they have as many
/// points, else a copy of the nearer one; none for the first station.
fn points_for_new_station(hull: &Hull, x: f64) -> (Vec<Vec2>, Vec<usize>) {
    let at = hull.stations.partition_point(|s| s.x < x);
    let before = at.checked_sub(1).and_then(|i| hull.stations.get(i));
    let after = hull.stations.get(at);
    match (before, after) {
        (Some(a), Some(b)) if a.points.len() == b.points.len() && a.knuckles == b.knuckles => {
            let w = (x - a.x) / (b.x - a.x);
            let pts = a
                .points
                .iter()
                .zip(&b.points)
                .map(|(p, q)| [p[0] + w * (q[0] - p[0]), p[1] + w * (q[1] - p[1])])
                .collect();
            (pts, a.knuckles.clone())
        }
        (Some(a), Some(b)) => {
            let near = if x - a.x <= b.x - x { a } else { b };
            (near.points.clone(), near.knuckles.clone())
        }
        (Some(s), None) | (None, Some(s)) => (s.points.clone(), s.knuckles.clone()),
        (None, None) => (Vec::new(), Vec::new()),
    }
}

/// Gives the stations from `from` on their displayed names, so that inserting or removing a
/// station before them does not rename them (default names follow the index).
fn freeze_names(hull: &mut Hull, from: usize) {
    for k in from..hull.stations.len() {
        if hull.stations[k].name.is_none() {
            hull.stations[k].name = Some(hull.station_name(k));
        }
    }
}

fn add_station(app: &mut App, x: f64) {
    let added = app.edit(|hull, sel| {
        if let Some(i) = hull.stations.iter().position(|s| s.x == x) {
            return Err(format!(
                "no station added: {} is already at x = {x}",
                hull.station_name(i)
            ));
        }
        let (points, knuckles) = points_for_new_station(hull, x);
        let at = hull.stations.partition_point(|s| s.x < x);
        freeze_names(hull, at);
        let np = points.len();
        let mut st = Station::new(x, points);
        st.knuckles = knuckles;
        // The others keep their names: the new one takes its index's default name, or the
        // next free one after it (there are only so many taken).
        let taken: Vec<String> = (0..hull.stations.len())
            .map(|k| hull.station_name(k))
            .collect();
        st.name = (at..)
            .map(|k| format!("ST{k}"))
            .find(|name| !taken.contains(name));
        hull.stations.insert(at, st);
        sel.station = at;
        sel.point = 0;
        sel.control = 0;
        let how = if np == 0 {
            "no points yet: o inserts the first".to_string()
        } else {
            format!("{np} points from its neighbours")
        };
        Ok(format!(
            "station {} added at x = {x}, {how}",
            hull.station_name(at)
        ))
    });
    if added {
        app.pane = Pane::Points;
    }
}

fn toggle_knuckle(app: &mut App) {
    let i = app.sel.station;
    let j = app.sel.point;
    let n = point_count(app);
    if n < 3 || j == 0 || j + 1 >= n {
        app.error(format!(
            "a knuckle must be an interior point (1 to {})",
            n.saturating_sub(2)
        ));
        return;
    }
    app.edit(|hull, _| {
        let name = hull.station_name(i);
        let st = hull.stations.get_mut(i).ok_or("no such station")?;
        let on = match st.knuckles.binary_search(&j) {
            Ok(k) => {
                st.knuckles.remove(k);
                false
            }
            Err(k) => {
                st.knuckles.insert(k, j);
                true
            }
        };
        // The hand-set pieces no longer match the knuckles: fit afresh.
        let dropped = st.control.take().is_some();
        st.control_pieces = None;
        let note = if dropped {
            ", hand-set control points dropped"
        } else {
            ""
        };
        Ok(format!(
            "{name}: knuckle {} at point {j}{note}",
            if on { "set" } else { "removed" }
        ))
    });
}

fn enter_control(app: &mut App) {
    match app.fitted.stations.get(app.sel.station).map(|s| &s.result) {
        Some(Ok(_)) => {
            app.mode = Mode::Control;
            app.clamp_selection();
            app.info(format!(
                "control-point mode: {}/{} select, hjkl move (HJKL 10x), {} back",
                app.keymap.first_key(Action::NextControl),
                app.keymap.first_key(Action::PrevControl),
                app.keymap.first_key(Action::LeaveControl)
            ));
        }
        Some(Err(e)) => app.error(format!("no curve to edit: the fit failed ({e})")),
        None => app.error("no station selected"),
    }
}

fn move_control(app: &mut App, dir: [f64; 2]) {
    let Some((mut control, pieces)) = app.control_points() else {
        app.error("no control points: the station has no curve");
        return;
    };
    let k = app.sel.control;
    let Some(p) = control.get_mut(k) else {
        app.error("no control point selected");
        return;
    };
    // 1/200 of the section's diagonal per step: fine enough for fairing, the same in any unit.
    let step = app.station_size() / 200.0;
    p[0] += dir[0] * step;
    p[1] += dir[1] * step;
    let moved = *p;
    let i = app.sel.station;
    app.edit(|hull, _| {
        let name = hull.station_name(i);
        let st = hull.stations.get_mut(i).ok_or("no such station")?;
        st.control = Some(control);
        st.control_pieces = (pieces.len() > 1).then_some(pieces);
        Ok(format!(
            "{name}: control point {k} at ({}, {})",
            round_to(moved[0], step),
            round_to(moved[1], step)
        ))
    });
}

/// `v` rounded to about a tenth of `step`, for messages.
fn round_to(v: f64, step: f64) -> String {
    let digits = (-(step / 10.0).log10()).ceil().clamp(0.0, 12.0) as usize;
    format!("{v:.digits$}")
}

fn refit(app: &mut App) {
    let i = app.sel.station;
    let hand_set = app.station().is_some_and(|s| s.control.is_some());
    if !hand_set {
        app.info("the station is already fitted from its offsets");
        return;
    }
    app.edit(|hull, _| {
        let st = hull.stations.get_mut(i).ok_or("no such station")?;
        st.control = None;
        st.control_pieces = None;
        Ok(format!(
            "{} refitted from the offsets",
            hull.station_name(i)
        ))
    });
}

fn change_control_count(app: &mut App, delta: isize) {
    let i = app.sel.station;
    let degree = app.hull.fit_settings(i).degree;
    let Some((_, pieces)) = app.control_points() else {
        app.error("no curve: the fit failed");
        return;
    };
    // The count applies to each piece; start from the largest piece's.
    let current = pieces.iter().copied().max().unwrap_or(degree + 1);
    let new = current.saturating_add_signed(delta).max(degree + 1);
    if new == current {
        app.error(format!(
            "{current} control points is the least for degree {degree}"
        ));
        return;
    }
    app.edit(|hull, _| {
        let name = hull.station_name(i);
        let st = hull.stations.get_mut(i).ok_or("no such station")?;
        st.fit.control_points = Some(ControlPoints::Count(new));
        st.control = None;
        st.control_pieces = None;
        Ok(format!("{name}: {new} control points"))
    });
    app.clamp_selection();
}

fn change_smoothing(app: &mut App, factor: f64) {
    if app.station().is_none() {
        app.error("no station selected");
        return;
    }
    let i = app.sel.station;
    let current = app.hull.fit_settings(i).smoothing;
    // From zero, ×10 starts at a value too small to matter (1e-8); below 1e-12 is zero.
    let new = if current == 0.0 {
        if factor > 1.0 { 1e-8 } else { 0.0 }
    } else {
        let v = current * factor;
        if v < 1e-12 { 0.0 } else { v }
    };
    app.edit(|hull, _| {
        let name = hull.station_name(i);
        let st = hull.stations.get_mut(i).ok_or("no such station")?;
        st.fit.smoothing = Some(new);
        Ok(format!("{name}: smoothing {new:.0e}"))
    });
}

fn cycle_param(app: &mut App) {
    if app.station().is_none() {
        app.error("no station selected");
        return;
    }
    let i = app.sel.station;
    let new = app.hull.fit_settings(i).parameterization.cycle();
    app.edit(|hull, _| {
        let name = hull.station_name(i);
        let st = hull.stations.get_mut(i).ok_or("no such station")?;
        st.fit.parameterization = Some(new);
        Ok(format!("{name}: {} parameterization", new.as_str()))
    });
}

/// The file name shown in the status line.
pub fn file_label(file: Option<&Path>) -> String {
    file.map_or_else(
        || "[new hull]".to_string(),
        |p| {
            p.file_name().map_or_else(
                || p.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            )
        },
    )
}
