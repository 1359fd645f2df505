//! The explorer's numbers at the current s: where the clock is, each method's quaternion
//! `q(s) = <x, y, z, w>` with its angular speed (and LERP's |q|), and the selected method's
//! formula with its values put in. Every number comes from the math layer (`Spline::terms`,
//! `interp_sample`); this only writes them.

use glam::DQuat;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};

use crate::math::interp_path::{Method, Terms};
use crate::math::interp_sample::angular_speed;
use crate::text::{Said, ui};
use crate::tui::explorer::{Explorer, style};
use crate::tui::matrix_view::format_number as num;
use crate::tui::view::clip;
use crate::tui::view::room::room;
use crate::tui::view::section::heading;
use crate::tui::view::theme::Theme;
use crate::tui::view::wrap::{wrap, wrap_plain};

/// The narrowest the lesson lays the readout out (its text column's least width): the
/// width at which it has the most lines, which bounds how far `]` scrolls it.
pub const NARROWEST: u16 = 30;

fn quat(q: DQuat) -> String {
    format!("<{}, {}, {}, {}>", num(q.x), num(q.y), num(q.z), num(q.w))
}

/// The clock's line: `s 1.250 · q1 → q2, t 0.250 · ▶ 0.5 keys/s`.
fn clock_line(x: &Explorer, theme: &Theme) -> Line<'static> {
    let c = &x.clock;
    let segments = x.tracks.end.max(1.0) as usize;
    let i = (c.s.floor().max(0.0) as usize).min(segments - 1);
    let t = c.s - i as f64;
    let state = if c.playing {
        format!("{} {}", theme.pick("▶", ">"), theme.say(ui::PLAYING))
    } else {
        format!("{} {}", theme.pick("❚❚", "||"), theme.say(ui::PAUSED))
    };
    let text = format!(
        "s {} {} q{} {} q{}, t {} {} {state} {}/s",
        num(c.s),
        theme.pick("·", "-"),
        i + 1,
        theme.pick("→", "->"),
        i + 2,
        num(t),
        theme.pick("·", "-"),
        crate::expr::value::fmt_num(c.speed_value()),
    );
    Line::from(vec![Span::styled(text, theme.heading())])
}

/// `q` as `<x,y,z,w>`, without the spaces, for a narrow readout.
fn quat_narrow(q: DQuat) -> String {
    format!("<{},{},{},{}>", num(q.x), num(q.y), num(q.z), num(q.w))
}

/// One method's line: its glyph and name and `q(s)`, or why it cannot run on the keys;
/// `narrow`: the glyph alone (the plot's legend names it) and `q(s)` without spaces.
fn method_line(x: &Explorer, m: Method, theme: &Theme, narrow: bool) -> Line<'static> {
    let name = if narrow {
        format!("{} ", style::glyph(m))
    } else {
        format!("{} {:<5} ", style::glyph(m), m.name())
    };
    let mark = Span::styled(name, style::line(m, theme.colors));
    let text = match x.tracks.get(m).map(|t| &t.sampled) {
        None => String::new(),
        Some(Err(_)) => {
            return Line::from(vec![
                mark,
                Span::styled(
                    format!("{} {}", theme.warning(), theme.say(ui::NO_PATH)),
                    theme.caution(),
                ),
            ]);
        }
        Some(Ok(sampled)) => sampled
            .spline
            .value(x.clock.s)
            .map(if narrow { quat_narrow } else { quat })
            .unwrap_or_default(),
    };
    Line::from(vec![mark, Span::raw(text)])
}

/// The speeds: `dθ/ds: ~ 0.500 o 0.524 * 0.262 |q| 1.000`, each after its method's glyph.
fn speed_line(x: &Explorer, theme: &Theme) -> Line<'static> {
    let mut spans = vec![Span::raw(theme.text("dθ/ds:").into_owned())];
    let mut norm = None;
    for t in &x.tracks.tracks {
        let Ok(sampled) = &t.sampled else { continue };
        let speed = angular_speed(&sampled.spline, x.clock.s).map_or_else(|_| "-".into(), num);
        spans.push(Span::styled(
            format!(" {} {speed}", style::glyph(t.method)),
            style::line(t.method, theme.colors),
        ));
        if t.method == Method::Lerp {
            norm = sampled.spline.norm(x.clock.s).ok();
        }
    }
    if let Some(n) = norm {
        spans.push(Span::styled(
            format!("  |q| {}", num(n)),
            style::norm(theme.colors),
        ));
    }
    Line::from(spans)
}

/// The selected method's formula, then the same with its numbers, one term a line; keys
/// and tangents are numbered from 1.
fn formula_lines(m: Method, terms: &Terms, theme: &Theme) -> Vec<String> {
    let (i, j) = (terms.segment + 1, terms.segment + 2);
    let (w1, w2) = terms.weights;
    let mut out = match m {
        Method::Lerp => vec![
            format!("LERP = (1 − t) q{i} + t q{j}"),
            format!("  = {} q{i} + {} q{j}", num(w1), num(w2)),
        ],
        Method::Slerp => vec![
            format!("SLERP = sin((1−t)θ)/sin θ q{i} + sin(tθ)/sin θ q{j}"),
            format!(
                "  θ = {}: = {} q{i} + {} q{j}",
                num(terms.theta),
                num(w1),
                num(w2)
            ),
        ],
        Method::Squad | Method::SquadPrinted => match &terms.squad {
            Some(sq) => vec![
                format!("SQUAD = slerp(p, r, h), h = 2t(1 − t) = {}", num(sq.blend)),
                format!("  p = slerp(q{i}, q{j}, t) = {}", quat(sq.between_keys)),
                format!("  r = slerp(a{i}, a{j}, t) = {}", quat(sq.between_tangents)),
                format!("  a{i} = {}", quat(sq.tangents.0)),
                format!("  a{j} = {}", quat(sq.tangents.1)),
            ],
            None => Vec::new(),
        },
    };
    out.push(format!("  q{i} = {}", quat(terms.keys.0)));
    out.push(format!("  q{j} = {}", quat(terms.keys.1)));
    out.push(format!("  {} = {}", m.name(), quat(terms.value)));
    out.into_iter()
        .map(|l| theme.text(&l).into_owned())
        .collect()
}

/// Why methods cannot run, each reason once with the methods it stops, wrapped to `width`.
fn error_lines(x: &Explorer, theme: &Theme, width: usize) -> Vec<Line<'static>> {
    let mut reasons: Vec<(String, Vec<&str>)> = Vec::new();
    for t in &x.tracks.tracks {
        if let Err(e) = &t.sampled {
            let msg = Said::from(e.clone()).get(theme.lang).to_string();
            match reasons.iter_mut().find(|(m, _)| *m == msg) {
                Some((_, names)) => names.push(t.method.name()),
                None => reasons.push((msg, vec![t.method.name()])),
            }
        }
    }
    reasons
        .into_iter()
        .flat_map(|(msg, names)| {
            let text = format!("{} {}: {}", theme.warning(), names.join(", "), msg);
            wrap_plain(&theme.text(&text), theme.caution(), width)
        })
        .collect()
}

/// `line` as it is when it fits in `width`, else wrapped at its spaces with its first
/// `keep` spans (a method's glyph and name) in front and the rest of the lines indented
/// under what follows them: `~ LERP  <0.000, 0.000,` / `        0.000, 1.000>`.
fn hung(line: Line<'static>, keep: usize, width: usize) -> Vec<Line<'static>> {
    if line.width() <= width {
        return vec![line];
    }
    let (head, rest) = line.spans.split_at(keep.min(line.spans.len()));
    // The space between the head and the rest, which wrapping the rest would drop.
    let mut head = head.to_vec();
    if rest.first().is_some_and(|s| s.content.starts_with(' ')) {
        head.push(Span::raw(" "));
    }
    let head_width: usize = head.iter().map(Span::width).sum();
    let mut out = Vec::new();
    // A head that leaves too little room beside it gets a line of its own.
    let indent = if head_width + 8 > width {
        out.push(Line::from(head.clone()));
        2
    } else {
        head_width
    };
    let pieces = wrap(rest, width.saturating_sub(indent).max(8));
    for (i, mut piece) in pieces.into_iter().enumerate() {
        let front = if i == 0 && out.is_empty() {
            head.clone()
        } else {
            vec![Span::raw(" ".repeat(indent))]
        };
        piece.spans.splice(0..0, front);
        out.push(piece);
    }
    out
}

/// The clock line, a line per method and the speeds, each wrapped to `width`.
fn compact(x: &Explorer, theme: &Theme, width: usize) -> Vec<Line<'static>> {
    let mut out = hung(clock_line(x, theme), 0, width);
    if x.keys.is_err() {
        return out;
    }
    for &m in &x.methods {
        let full = method_line(x, m, theme, false);
        if full.width() <= width {
            out.push(full);
        } else {
            out.extend(hung(method_line(x, m, theme, true), 1, width));
        }
    }
    out.extend(hung(speed_line(x, theme), 1, width));
    out
}

/// Every line of the readout at `width`, most important first.
pub fn lines(x: &Explorer, theme: &Theme, width: usize) -> Vec<Line<'static>> {
    let mut out = compact(x, theme, width);
    if let Err(e) = &x.keys {
        out.push(Line::styled(
            format!("{} {}", theme.warning(), theme.text(e.get(theme.lang))),
            theme.caution(),
        ));
        return out;
    }
    out.extend(error_lines(x, theme, width));
    let terms = x
        .tracks
        .get(x.selected)
        .and_then(|t| t.sampled.as_ref().ok())
        .and_then(|s| s.spline.terms(x.clock.s).ok());
    if let Some(terms) = terms {
        // A line wider than the readout wraps at its spaces, the rest indented under it.
        for l in formula_lines(x.selected, &terms, theme) {
            if Line::raw(l.as_str()).width() <= width {
                out.push(Line::styled(l, theme.formula()));
                continue;
            }
            let indent = l.len() - l.trim_start().len();
            let room = width.saturating_sub(indent + 4).max(8);
            for (i, mut piece) in wrap_plain(&l, theme.formula(), room)
                .into_iter()
                .enumerate()
            {
                let pad = if i == 0 { indent } else { indent + 4 };
                piece
                    .spans
                    .insert(0, ratatui::text::Span::raw(" ".repeat(pad)));
                out.push(piece);
            }
        }
    }
    out
}

/// The widest of the clock, method and speed lines unwrapped (the formula's lines wrap).
pub fn width(x: &Explorer, theme: &Theme) -> u16 {
    let widest = compact(x, theme, usize::MAX).iter().map(room).max();
    u16::try_from(widest.unwrap_or(0)).unwrap_or(u16::MAX)
}

/// Rows the readout needs at `width`, its heading included: `(at least, everything)`:
/// at least the clock, a line per method and the speeds, as wrapped at `width`.
pub fn height(x: &Explorer, theme: &Theme, width: u16) -> (u16, u16) {
    let rows = |n: usize| u16::try_from(n + 1).unwrap_or(u16::MAX);
    let width = usize::from(width);
    let all = rows(lines(x, theme, width).len());
    // An explorer whose keys do not evaluate shows its error, in fewer lines.
    (rows(compact(x, theme, width).len()).min(all), all)
}

/// Draws the readout under a heading, from its line `scroll` on (`[` `]`, kept inside
/// the lines); when its lines do not all fit, the first row says how many are above
/// (`↑ 3 more lines above: [`) and the last how many are left out below, in the words of
/// `below` (`↓ 4 more lines below`, or the key that shows them), so that nothing goes
/// silently.
pub fn render(
    x: &Explorer,
    theme: &Theme,
    (scroll, below): (usize, crate::text::Msg),
    area: Rect,
    buf: &mut Buffer,
) {
    if area.is_empty() {
        return;
    }
    let note = theme.say(if x.shortest {
        ui::SHORTEST_ON
    } else {
        ui::SHORTEST_OFF
    });
    let inner = heading(buf, area, theme.say(ui::INTERPOLATION), note, false, theme);
    let width = usize::from(inner.width);
    let all = lines(x, theme, width);
    let rows = usize::from(inner.height);
    let notice = |key: crate::text::Msg, arrow: (&'static str, &'static str), n: usize| {
        let more = key.fill(
            theme.lang,
            &[("arrow", &theme.pick(arrow.0, arrow.1)), ("n", &n)],
        );
        Line::styled(more, theme.dim())
    };
    let mut shown = Vec::new();
    if all.len() > rows && rows >= 3 {
        // The first line shown, so that the last page ends with the last line.
        let first = scroll.min(all.len() - (rows - 1));
        if first > 0 {
            shown.push(notice(ui::READOUT_MORE_ABOVE, ("↑", "^"), first));
        }
        let room = rows - shown.len();
        let rest = all.len() - first;
        if rest > room {
            shown.extend(all[first..first + room - 1].iter().cloned());
            shown.push(notice(below, ("↓", "v"), rest - (room - 1)));
        } else {
            shown.extend(all[first..].iter().cloned());
        }
    } else if all.len() > rows && rows >= 2 {
        let left_out = all.len() - (rows - 1);
        shown.extend(all.into_iter().take(rows - 1));
        shown.push(notice(below, ("↓", "v"), left_out));
    } else {
        shown = all;
    }
    for (y, line) in (inner.y..inner.bottom()).zip(shown) {
        clip::put(buf, inner.x, y, &line, inner.width, theme.glyphs);
    }
}
