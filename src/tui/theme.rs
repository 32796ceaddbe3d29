//! Colours, or bold/reverse under `NO_COLOR`, and the plot marker.

use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;

/// The plot marker of the canvases (`--marker`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PlotMarker {
    /// Braille dots, 2×4 per cell (the finest).
    #[default]
    Braille,
    /// Half blocks, 1×2 per cell.
    HalfBlock,
    /// One dot per cell.
    Dot,
}

impl PlotMarker {
    /// The ratatui marker.
    pub fn symbol(self) -> Marker {
        match self {
            PlotMarker::Braille => Marker::Braille,
            PlotMarker::HalfBlock => Marker::HalfBlock,
            PlotMarker::Dot => Marker::Dot,
        }
    }
}

/// How things look: the marker and whether colour is used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Look {
    /// The canvas marker.
    pub marker: PlotMarker,
    /// No colour (the `NO_COLOR` convention): emphasis by bold and reverse only.
    pub mono: bool,
}

impl Look {
    fn color(&self, c: Color) -> Color {
        if self.mono { Color::Reset } else { c }
    }

    /// The fit points.
    pub fn points(&self) -> Color {
        self.color(Color::White)
    }

    /// The fitted curve.
    pub fn curve(&self) -> Color {
        self.color(Color::Cyan)
    }

    /// The control polygon.
    pub fn polygon(&self) -> Color {
        self.color(Color::DarkGray)
    }

    /// The control points.
    pub fn control(&self) -> Color {
        self.color(Color::Magenta)
    }

    /// The selected point or control point.
    pub fn selected(&self) -> Color {
        self.color(Color::Yellow)
    }

    /// The design waterline.
    pub fn waterline(&self) -> Color {
        self.color(Color::Blue)
    }

    /// Axes and the centreline.
    pub fn axis(&self) -> Color {
        self.color(Color::Gray)
    }

    /// Sections other than the selected one (body plan).
    pub fn other(&self) -> Color {
        self.color(Color::Green)
    }

    /// The table cell under the cursor.
    pub fn cursor(&self) -> Style {
        Style::new().add_modifier(Modifier::REVERSED | Modifier::BOLD)
    }

    /// The selected row (outside the cursor cell).
    pub fn row(&self) -> Style {
        if self.mono {
            Style::new().add_modifier(Modifier::BOLD)
        } else {
            Style::new()
                .bg(Color::Indexed(236))
                .add_modifier(Modifier::BOLD)
        }
    }

    /// Column headers.
    pub fn header(&self) -> Style {
        Style::new()
            .fg(self.color(Color::Yellow))
            .add_modifier(Modifier::BOLD)
    }

    /// Errors and outliers.
    pub fn error(&self) -> Style {
        if self.mono {
            Style::new().add_modifier(Modifier::BOLD | Modifier::REVERSED)
        } else {
            Style::new().fg(Color::Red).add_modifier(Modifier::BOLD)
        }
    }

    /// Informative messages.
    pub fn info(&self) -> Style {
        Style::new().fg(self.color(Color::Green))
    }

    /// Less important text (hints, units).
    pub fn dim(&self) -> Style {
        if self.mono {
            Style::new()
        } else {
            Style::new().fg(Color::DarkGray)
        }
    }

    /// The border of the focused block.
    pub fn focus(&self) -> Style {
        if self.mono {
            Style::new().add_modifier(Modifier::BOLD)
        } else {
            Style::new().fg(Color::Cyan)
        }
    }

    /// The mode badge of the status line.
    pub fn badge(&self) -> Style {
        if self.mono {
            Style::new().add_modifier(Modifier::REVERSED | Modifier::BOLD)
        } else {
            Style::new()
                .fg(Color::Black)
                .bg(Color::Cyan)
                .add_modifier(Modifier::BOLD)
        }
    }
}
