//! The preview pane: its drawing mode, side and size (`h`, `v` and `z` switch them), and the
//! preview of the relaxed state seen from the front or the back: the yarns (the geometry
//! stage's curves, [`super::yarns`], rasterised in Braille on the worker) in their colours, the
//! near layer over the far one, or a heat map of how far the masses moved, at their nominal
//! places; with the solver's state below.

use crossterm::event::{KeyCode, KeyEvent};
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::text::Line;
use ratatui::widgets::{Block, Paragraph};

use super::app::{App, Pane, Preview, RelaxState};
use super::grid::{border, yarn_color};
use super::yarns::DEPTH_LEVELS;

/// How the preview draws the relaxed state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PreviewMode {
    /// The yarns of the relaxed state.
    Yarns,
    /// The displacement of the masses at their nominal places, shaded.
    HeatMap,
}

/// The preview pane's own state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PreviewPane {
    pub mode: PreviewMode,
    /// Seen from the back: mirrored left to right, the back bed in front.
    pub back: bool,
    /// The pane fills the screen (above the status bar), for more dots per stitch.
    pub full: bool,
    /// The inner area in the last frame.
    pub area: Rect,
}

impl Default for PreviewPane {
    fn default() -> PreviewPane {
        PreviewPane {
            mode: PreviewMode::Yarns,
            back: false,
            full: false,
            area: Rect::default(),
        }
    }
}

impl PreviewPane {
    /// `h` switches the mode (yarns, heat map), `v` the side, `z` the size; false for any
    /// other key.
    pub fn key(&mut self, key: KeyEvent) -> bool {
        match key.code {
            KeyCode::Char('h') => {
                self.mode = match self.mode {
                    PreviewMode::Yarns => PreviewMode::HeatMap,
                    PreviewMode::HeatMap => PreviewMode::Yarns,
                };
            }
            KeyCode::Char('v') => self.back = !self.back,
            KeyCode::Char('z') => self.full = !self.full,
            _ => return false,
        }
        true
    }
}

pub fn draw(frame: &mut Frame, area: Rect, app: &mut App) {
    let stale = app
        .relaxed
        .as_ref()
        .is_some_and(|p| p.generation != app.generation);
    let what = match app.preview.mode {
        PreviewMode::Yarns => "yarns",
        PreviewMode::HeatMap => "displacement",
    };
    let side = if app.preview.back { "back" } else { "front" };
    let version = if stale { " · previous version" } else { "" };
    let title = format!(" Preview · {what} · {side}{version} · h v z switch ");
    let block = Block::bordered()
        .title(title)
        .border_style(border(app.focus == Pane::Preview));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    app.preview.area = inner;
    let [picture, text] =
        Layout::vertical([Constraint::Min(1), Constraint::Length(2)]).areas(inner);
    let Some(preview) = &app.relaxed else {
        let waiting = match app.relax {
            RelaxState::Blocked => "Nothing to relax: the file has errors.",
            RelaxState::Failed => "The model could not be relaxed (see the diagnostics).",
            _ => "Relaxing…",
        };
        frame.render_widget(Paragraph::new(waiting), inner);
        return;
    };
    match app.preview.mode {
        PreviewMode::Yarns => draw_yarns(frame, picture, preview, app.preview.back),
        PreviewMode::HeatMap => draw_heat_map(frame, picture, preview, app.preview.back),
    }
    frame.render_widget(Paragraph::new(summary(preview)), text);
}

/// The yarns from the chosen side: the worker's Braille cells, each in the colour of the nearest
/// yarn in it, the far side darker.
fn draw_yarns(frame: &mut Frame, area: Rect, preview: &Preview, back: bool) {
    let Some(yarns) = &preview.yarns else {
        frame.render_widget(Paragraph::new("Drawing the yarns…"), area);
        return;
    };
    let raster = if back {
        &yarns.back.raster
    } else {
        &yarns.front.raster
    };
    // Per yarn and depth level: the far side darker.
    let levels = usize::from(DEPTH_LEVELS);
    let colors: Vec<Color> = (0..preview.diagram.yarns.len().max(1))
        .flat_map(|yarn| {
            let color = yarn_color(&preview.diagram, yarn as u32);
            (0..levels)
                .map(move |level| shaded(color, 0.45 + 0.55 * level as f64 / (levels - 1) as f64))
        })
        .collect();
    let (columns, lines) = (usize::from(raster.cells.0), usize::from(raster.cells.1));
    if columns == 0 || lines == 0 {
        return;
    }
    // A raster of another size (the pane just changed) is stretched, cell by cell, until the
    // yarns are sampled again for this one.
    let (width, height) = (usize::from(area.width), usize::from(area.height));
    let buffer = frame.buffer_mut();
    for line in 0..area.height {
        for column in 0..area.width {
            let at = usize::from(line) * lines / height * columns
                + usize::from(column) * columns / width;
            let bits = raster.dots[at];
            let Some(symbol) = char::from_u32(0x2800 + u32::from(bits)).filter(|_| bits != 0)
            else {
                continue;
            };
            let (yarn, shade) = raster.color[at];
            let color = colors[(yarn as usize * levels + usize::from(shade)).min(colors.len() - 1)];
            if let Some(cell) = buffer.cell_mut((area.x + column, area.y + line)) {
                cell.set_char(symbol).set_fg(color);
            }
        }
    }
}

/// A colour darkened by `factor` (1: as it is).
fn shaded(color: Color, factor: f64) -> Color {
    match color {
        Color::Rgb(r, g, b) => {
            let scale = |c: u8| (f64::from(c) * factor).round() as u8;
            Color::Rgb(scale(r), scale(g), scale(b))
        }
        other => other,
    }
}

/// Shades from no displacement to the largest.
const SHADES: [char; 5] = ['·', '░', '▒', '▓', '█'];

/// A chart of displacement: the knitting rows bottom to top and the needles left to right,
/// stretched over the area, each cell shaded by the largest displacement of the masses formed
/// there relative to the largest of all; the scale on the last line.
fn draw_heat_map(frame: &mut Frame, area: Rect, preview: &Preview, back: bool) {
    let model = &preview.model;
    let masses = &model.masses;
    let (rows, wales) = (preview.diagram.rows.len(), preview.diagram.wales as usize);
    if area.height < 2 || area.width == 0 || rows == 0 || wales == 0 {
        return;
    }
    let pitch = model.params.wale_pitch;
    let mut moved = vec![f64::NAN; rows * wales];
    let mut largest = 0.0f64;
    for (i, (start, end)) in model
        .positions
        .iter()
        .zip(preview.positions.iter())
        .enumerate()
    {
        let distance = ((end[0] - start[0]).powi(2)
            + (end[1] - start[1]).powi(2)
            + (end[2] - start[2]).powi(2))
        .sqrt()
            / pitch;
        let at = masses.row[i] as usize * wales + masses.needle[i] as usize - 1;
        if let Some(cell) = moved.get_mut(at) {
            *cell = if cell.is_nan() {
                distance
            } else {
                cell.max(distance)
            };
        }
        largest = largest.max(distance);
    }
    let (columns, lines) = (usize::from(area.width), usize::from(area.height - 1));
    // The needles (or rows) a cell covers: at least one, so a small pattern is stretched.
    let span = |cell: usize, cells: usize, count: usize| {
        let first = cell * count / cells;
        first..((cell + 1) * count / cells).max(first + 1).min(count)
    };
    let buffer = frame.buffer_mut();
    for line in 0..lines {
        let row_range = span(lines - 1 - line, lines, rows);
        for column in 0..columns {
            let needles = span(
                if back { columns - 1 - column } else { column },
                columns,
                wales,
            );
            let value = row_range
                .clone()
                .flat_map(|row| {
                    moved[row * wales + needles.start..row * wales + needles.end].iter()
                })
                .copied()
                .filter(|v| !v.is_nan())
                .fold(f64::NAN, f64::max);
            if value.is_nan() {
                continue;
            }
            let share = if largest > 0.0 { value / largest } else { 0.0 };
            let shade =
                ((share * (SHADES.len() - 1) as f64).round() as usize).min(SHADES.len() - 1);
            let (x, y) = (area.x + column as u16, area.y + line as u16);
            if let Some(cell) = buffer.cell_mut((x, y)) {
                cell.set_char(SHADES[shade])
                    .set_style(Style::new().fg(heat(share)));
            }
        }
    }
    let scale = format!(
        "moved 0 {} {largest:.2} pitches",
        SHADES.iter().collect::<String>()
    );
    buffer.set_stringn(
        area.x,
        area.bottom() - 1,
        scale,
        usize::from(area.width),
        Style::new().fg(Color::Gray),
    );
}

/// Blue for no displacement through yellow to red for the largest.
fn heat(share: f64) -> Color {
    let share = share.clamp(0.0, 1.0);
    let (r, g, b) = if share < 0.5 {
        let t = share * 2.0;
        (60.0 + 195.0 * t, 90.0 + 140.0 * t, 200.0 - 150.0 * t)
    } else {
        let t = (share - 0.5) * 2.0;
        (255.0, 230.0 - 170.0 * t, 50.0 - 20.0 * t)
    };
    Color::Rgb(r as u8, g as u8, b as u8)
}

/// Two lines: the solver's state, and how far the masses moved.
fn summary(preview: &Preview) -> Vec<Line<'static>> {
    let stats = &preview.stats;
    let state = if stats.converged {
        "converged"
    } else if stats.cancelled {
        "stopped by an edit"
    } else {
        "not converged"
    };
    let color = if stats.converged {
        Color::Green
    } else {
        Color::Yellow
    };
    vec![
        Line::styled(
            format!(
                "{state} · residual {:.2e} · {} steps",
                stats.residual, stats.steps
            ),
            Style::new().fg(color),
        ),
        Line::styled(
            format!(
                "moved up to {:.2} pitches · {} masses",
                stats.displacement.0,
                preview.model.masses.len()
            ),
            Style::new().fg(Color::Gray),
        ),
    ]
}
