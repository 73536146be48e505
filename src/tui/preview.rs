//! The preview pane: its drawing mode and side (`m` and `v` switch them), and the preview of
//! the relaxed state seen from the front or the back: every mass drawn in Braille at its relaxed
//! position (in its yarn's colour, the near bed over the far one) over its nominal one (grey),
//! or a heat map of how far the masses moved, at their nominal places; with the solver's state
//! below.

use crossterm::event::{KeyCode, KeyEvent};
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::Line;
use ratatui::widgets::canvas::{Canvas, Points};
use ratatui::widgets::{Block, Paragraph};

use super::app::{App, Pane, Preview, RelaxState};
use super::grid::{border, yarn_color};
use crate::diagram::Bed;

/// How the preview draws the relaxed state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PreviewMode {
    /// Every mass at its relaxed position over its nominal one.
    Masses,
    /// The displacement of the masses at their nominal places, shaded.
    HeatMap,
}

/// The preview pane's own state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PreviewPane {
    pub mode: PreviewMode,
    /// Seen from the back: mirrored left to right, the back bed in front.
    pub back: bool,
    /// The inner area in the last frame.
    pub area: Rect,
}

impl Default for PreviewPane {
    fn default() -> PreviewPane {
        PreviewPane {
            mode: PreviewMode::Masses,
            back: false,
            area: Rect::default(),
        }
    }
}

impl PreviewPane {
    /// `m` switches the mode, `v` the side; false for any other key.
    pub fn key(&mut self, key: KeyEvent) -> bool {
        match key.code {
            KeyCode::Char('m') => {
                self.mode = match self.mode {
                    PreviewMode::Masses => PreviewMode::HeatMap,
                    PreviewMode::HeatMap => PreviewMode::Masses,
                };
            }
            KeyCode::Char('v') => self.back = !self.back,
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
        PreviewMode::Masses => "relaxed masses",
        PreviewMode::HeatMap => "displacement",
    };
    let side = if app.preview.back { "back" } else { "front" };
    let version = if stale { " · previous version" } else { "" };
    let title = format!(" Preview · {what} · {side}{version} · m v switch ");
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
        PreviewMode::Masses => draw_masses(frame, picture, preview, app.preview.back),
        PreviewMode::HeatMap => draw_heat_map(frame, picture, preview, app.preview.back),
    }
    frame.render_widget(Paragraph::new(summary(preview)), text);
}

/// World bounds for an area, keeping the aspect ratio (a cell is about twice as tall as wide).
fn bounds(area: Rect, points: &[(f64, f64)], pad: f64) -> Option<([f64; 2], [f64; 2])> {
    let (mut low, mut high) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for &(x, y) in points {
        low = [low[0].min(x), low[1].min(y)];
        high = [high[0].max(x), high[1].max(y)];
    }
    if !(low[0].is_finite() && low[1].is_finite() && high[0].is_finite() && high[1].is_finite()) {
        return None;
    }
    let (mut width, mut height) = (high[0] - low[0] + 2.0 * pad, high[1] - low[1] + 2.0 * pad);
    let cells = f64::from(area.width.max(1)) / (2.0 * f64::from(area.height.max(1)));
    if width / height < cells {
        width = height * cells;
    } else {
        height = width / cells;
    }
    let centre = [(low[0] + high[0]) / 2.0, (low[1] + high[1]) / 2.0];
    Some((
        [centre[0] - width / 2.0, centre[0] + width / 2.0],
        [centre[1] - height / 2.0, centre[1] + height / 2.0],
    ))
}

fn draw_masses(frame: &mut Frame, area: Rect, preview: &Preview, back: bool) {
    let model = &preview.model;
    // Seen from the back, x runs the other way.
    let mirror = if back { -1.0 } else { 1.0 };
    let nominal: Vec<(f64, f64)> = model
        .positions
        .iter()
        .map(|p| (mirror * p[0], p[1]))
        .collect();
    let relaxed: Vec<(f64, f64)> = preview
        .positions
        .iter()
        .map(|p| (mirror * p[0], p[1]))
        .collect();
    let mut all = nominal.clone();
    all.extend_from_slice(&relaxed);
    let Some((x_bounds, y_bounds)) = bounds(area, &all, 0.5 * model.params.wale_pitch) else {
        return;
    };
    // The far bed's masses first, so the near bed's are drawn over them.
    let near = if back { Bed::Back } else { Bed::Front };
    let yarns = preview.diagram.yarns.len().max(1);
    let mut by_yarn: Vec<Vec<(f64, f64)>> = vec![Vec::new(); 2 * yarns];
    for (i, &point) in relaxed.iter().enumerate() {
        let yarn = (model.masses.yarn[i] as usize).min(yarns - 1);
        let layer = usize::from(model.masses.bed[i] == near);
        by_yarn[layer * yarns + yarn].push(point);
    }
    let canvas = Canvas::default()
        .marker(Marker::Braille)
        .x_bounds(x_bounds)
        .y_bounds(y_bounds)
        .paint(|context| {
            context.draw(&Points {
                coords: &nominal,
                color: Color::DarkGray,
            });
            context.layer();
            for (group, points) in by_yarn.iter().enumerate() {
                context.draw(&Points {
                    coords: points,
                    color: yarn_color(&preview.diagram, (group % yarns) as u32),
                });
            }
        });
    frame.render_widget(canvas, area);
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
