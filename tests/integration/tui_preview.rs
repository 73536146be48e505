//! The preview draws the yarns of the relaxed state: the tuck mesh's loops and its two colours,
//! a cable's crossed legs, from the front and the back; the heat map stays one key away. Pinned
//! by `TestBackend` snapshots of the preview pane at 160 × 48.

use crossterm::event::KeyCode;
use knitc::tui::app::Pane;
use knitc::tui::{App, draw};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::style::Color;

use super::tui::{keys, open, press};

/// The preview pane's rows at 160 × 48 (inside its border), and the colours of its Braille
/// cells.
fn preview_pane(app: &mut App) -> (String, Vec<Color>) {
    let mut terminal = Terminal::new(TestBackend::new(160, 48)).unwrap();
    terminal.draw(|frame| draw(frame, app)).unwrap();
    let area = app.preview.area;
    let buffer = terminal.backend().buffer();
    let mut text = String::new();
    let mut colors = Vec::new();
    for y in area.top()..area.bottom() {
        for x in area.left()..area.right() {
            let cell = &buffer[(x, y)];
            text.push_str(cell.symbol());
            if cell
                .symbol()
                .chars()
                .any(|c| ('\u{2801}'..='\u{28ff}').contains(&c))
            {
                colors.push(cell.fg);
            }
        }
        text.push('\n');
    }
    (text, colors)
}

fn rgb(hex: u32) -> Color {
    Color::Rgb((hex >> 16) as u8, (hex >> 8) as u8, hex as u8)
}

/// Opens a file, its yarns sampled again for the 160 × 48 screen after the first frame, as the
/// running editor does.
fn open_at_160_by_48(path: &str) -> App {
    let mut app = open(path);
    let (first, _) = preview_pane(&mut app);
    app.settle();
    let (resampled, _) = preview_pane(&mut app);
    assert_ne!(first, resampled, "sampled for another size");
    app
}

#[test]
fn the_tuck_mesh_preview_shows_its_yarns_in_both_colours() {
    let mut app = open_at_160_by_48("examples/tuck_mesh.knit");
    let (front, colors) = preview_pane(&mut app);
    insta::assert_snapshot!("yarns_tuck_mesh_front", front);
    // The near side in the yarn's colour, the far side darker: count the cells of each
    // yarn's hue.
    let hue = |c: &Color, of: Color| match (c, of) {
        (Color::Rgb(r, g, b), Color::Rgb(r0, g0, b0)) => {
            let scale = f64::from(*r) / f64::from(r0);
            (scale - f64::from(*g) / f64::from(g0)).abs() < 0.05
                && (scale - f64::from(*b) / f64::from(b0)).abs() < 0.05
        }
        _ => false,
    };
    let cream = colors.iter().filter(|c| hue(c, rgb(0xefe6d2))).count();
    let rust = colors.iter().filter(|c| hue(c, rgb(0xb5532f))).count();
    // 12 of the 30 rows are rust: both colours cover a good part of the picture.
    assert!(
        cream > 4 * colors.len() / 10 && rust > 2 * colors.len() / 10,
        "{cream} cream, {rust} rust of {}",
        colors.len()
    );
    // The back, mirrored: the same picture's size, another picture.
    app.focus = Pane::Preview;
    keys(&mut app, "v");
    let (back, _) = preview_pane(&mut app);
    assert_ne!(back, front);
    // h: the heat map, and back to the yarns.
    keys(&mut app, "h");
    let (heat, _) = preview_pane(&mut app);
    assert!(heat.contains("moved 0"), "{heat}");
    keys(&mut app, "hv");
    assert_eq!(preview_pane(&mut app).0, front);
    // z: the preview fills the screen, its yarns sampled for it (more dots per stitch); Tab
    // gives the screen back to the panes.
    keys(&mut app, "z");
    let (coarse, _) = preview_pane(&mut app);
    app.settle();
    let (full, full_colors) = preview_pane(&mut app);
    assert_eq!(app.preview.area.width, 158, "{full}");
    assert_ne!(full, coarse, "sampled again for the whole screen");
    assert!(full_colors.len() > 3 * colors.len(), "{full}");
    press(&mut app, KeyCode::Tab);
    assert!(!app.preview.full);
    preview_pane(&mut app);
    app.settle();
    assert_eq!(preview_pane(&mut app).0, front);
}

#[test]
fn a_cable_preview_shows_its_crossed_yarns() {
    let mut app = open_at_160_by_48("examples/cable2x2.knit");
    let (front, colors) = preview_pane(&mut app);
    insta::assert_snapshot!("yarns_cable2x2_front", front);
    assert!(colors.len() > 400, "{} Braille cells", colors.len());
    // From the back the same dots, mirrored (one yarn on one bed, a symmetric cable), but the
    // crossing leg that was near is now far: another shading.
    app.focus = Pane::Preview;
    press(&mut app, KeyCode::Char('v'));
    let (_, back_colors) = preview_pane(&mut app);
    assert_eq!(back_colors.len(), colors.len());
    assert_ne!(back_colors, colors);
}
