//! The plot: each method's angular speed dθ/ds against s, LERP's |q(s)| on the same axis,
//! and a vertical line at the current s. Each line is drawn with its method's glyph (and
//! colour), so the lines differ without colour too. LERP's |q| lies under the speed lines.
//! Where two or more speed lines pass through one cell they take turns column by column
//! (`o*o*o*`): the selected method on the even columns, the others on the odd ones, so a
//! line that runs under another (SLERP's flat steps under SQUAD, LERP's hump beside them)
//! still shows all along, as a dashed line.

use std::collections::BTreeMap;

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::Line;
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, Widget};

use super::style;
use super::tracks::Tracks;
use crate::math::interp_path::Method;
use crate::tui::formula::Glyphs;
use crate::tui::view::clip;

/// The y axis stops here: LERP between nearly antipodal keys can be arbitrarily fast, and
/// SLERP never exceeds π; 2π keeps both readable.
pub const MAX_SPEED_SHOWN: f64 = std::f64::consts::TAU;
/// The glyph of the line at the current s.
pub const CURSOR_GLYPH: char = '|';

/// The plot at one s.
#[derive(Debug, Clone, Copy)]
pub struct SpeedChart<'a> {
    pub tracks: &'a Tracks,
    pub s: f64,
    /// The method turning the object: its line is drawn last, over the others.
    pub selected: Method,
    pub colors: bool,
    /// Axes in ASCII (`|`, `-`, `+`) instead of box-drawing lines.
    pub ascii: bool,
}

/// The box-drawing characters of the chart's axes, in ASCII.
fn ascii_axes(area: Rect, buf: &mut Buffer) {
    for y in area.top()..area.bottom() {
        for x in area.left()..area.right() {
            if let Some(cell) = buf.cell_mut((x, y)) {
                let plain = match cell.symbol() {
                    "│" => "|",
                    "─" => "-",
                    "└" | "┴" => "+",
                    _ => continue,
                };
                cell.set_symbol(plain);
            }
        }
    }
}

impl SpeedChart<'_> {
    /// The top of the y axis: a little above the largest value shown, at least 1 (|q|).
    pub fn y_top(&self) -> f64 {
        let most = self
            .tracks
            .tracks
            .iter()
            .filter_map(|t| t.sampled.as_ref().ok())
            .flat_map(|s| s.speed.iter().chain(&s.norm).map(|p| p.1))
            .filter(|v| v.is_finite())
            .fold(1.0f64, f64::max);
        (most * 1.1).min(MAX_SPEED_SHOWN)
    }
}

impl SpeedChart<'_> {
    /// The x labels between the ends, each centred on the column of its s (the graph
    /// starts right of the axes' corner and spans the rest of the area), and a tick `┴`
    /// on the axis at every key.
    fn inner_labels(&self, area: Rect, keys: usize, every: usize, buf: &mut Buffer) {
        let corner = area
            .positions()
            .find(|p| buf.cell(*p).is_some_and(|c| c.symbol() == "└"));
        let Some(corner) = corner else { return };
        let (left, y) = (corner.x + 1, corner.y + 1);
        let width = area.right().saturating_sub(left);
        if y >= area.bottom() || width < 2 || keys < 2 {
            return;
        }
        let glyphs = if self.ascii {
            Glyphs::Ascii
        } else {
            Glyphs::Unicode
        };
        for k in 1..keys {
            // A tick on the s axis at every key, where SLERP steps and SQUAD bends.
            let at = (k as f64 / keys as f64 * f64::from(width - 1)).round() as u16;
            if let Some(cell) = buf.cell_mut((left + at, corner.y))
                && cell.symbol() == "─"
            {
                cell.set_symbol("┴");
            }
        }
        for k in (every..keys).step_by(every) {
            let label = Line::from(k.to_string());
            let w = u16::try_from(label.width()).unwrap_or(u16::MAX);
            let at = (k as f64 / keys as f64 * f64::from(width - 1)).round() as u16;
            let x = (left + at).saturating_sub(w / 2);
            if x + w < area.right() {
                clip::put(buf, x, y, &label, w, glyphs);
            }
        }
    }
}

impl<'a> SpeedChart<'a> {
    /// The chart of `sets` on this plot's axes (the same for every subset of the lines, so
    /// that each line falls on the same cells alone as together).
    fn chart(&self, sets: Vec<Dataset<'a>>, top: f64) -> Chart<'a> {
        let end = self.tracks.end.max(1e-9);
        let keys = self.tracks.end.round().max(0.0) as usize;
        // The chart places only the ends (at the axis's ends); the labels between are
        // written at their true columns by `inner_labels`, where ratatui would spread them evenly.
        let x_labels = vec![Line::from("0"), Line::from(keys.to_string())];
        let y_labels = vec![Line::from("0"), Line::from(format!("{top:.1}"))];
        Chart::new(sets)
            .x_axis(Axis::default().bounds([0.0, end]).labels(x_labels))
            .y_axis(Axis::default().bounds([0.0, top]).labels(y_labels))
            .legend_position(None)
    }

    /// The speed line of `track`, with its glyph and colour.
    fn speed_line(&self, track: &'a super::tracks::Track) -> Option<Dataset<'a>> {
        let sampled = track.sampled.as_ref().ok()?;
        Some(
            Dataset::default()
                .data(&sampled.speed)
                .marker(Marker::Custom(style::glyph(track.method)))
                .graph_type(GraphType::Line)
                .style(style::line(track.method, self.colors)),
        )
    }

    /// The speed lines in the order they are drawn, the one on top first: the selected
    /// method, then the others from the first to the last.
    fn on_top_first(&self) -> Vec<&'a super::tracks::Track> {
        let mut order: Vec<_> = self
            .tracks
            .tracks
            .iter()
            .filter(|t| t.sampled.is_ok())
            .collect();
        order.sort_by_key(|t| t.method != self.selected);
        order
    }

    /// Where several speed lines share a cell, gives it to one of them in turn: the first
    /// (on top) on even columns, the others one after another on odd columns.
    fn take_turns(&self, area: Rect, top: f64, buf: &mut Buffer) {
        let order = self.on_top_first();
        let mut shared: BTreeMap<(u16, u16), Vec<Method>> = BTreeMap::new();
        for track in &order {
            let Some(line) = self.speed_line(track) else {
                continue;
            };
            let mut alone = Buffer::empty(area);
            self.chart(vec![line], top).render(area, &mut alone);
            let glyph = style::glyph(track.method).to_string();
            for p in area.positions() {
                if alone.cell(p).is_some_and(|c| c.symbol() == glyph) {
                    shared.entry((p.x, p.y)).or_default().push(track.method);
                }
            }
        }
        for ((x, y), methods) in shared {
            if methods.len() < 2 {
                continue;
            }
            let others = methods.len() - 1;
            let turn = if x % 2 == 0 {
                0
            } else {
                1 + usize::from(x / 2) % others
            };
            let m = methods[turn];
            if let Some(cell) = buf.cell_mut((x, y)) {
                cell.set_symbol(style::glyph(m).encode_utf8(&mut [0; 4]));
                cell.set_style(style::line(m, self.colors));
            }
        }
    }
}

impl Widget for &SpeedChart<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let area = area.intersection(*buf.area());
        if area.width < 8 || area.height < 3 {
            return;
        }
        let end = self.tracks.end.max(1e-9);
        let top = self.y_top();
        let s = if self.s.is_finite() {
            self.s.clamp(0.0, end)
        } else {
            0.0
        };
        let cursor = [(s, 0.0), (s, top)];
        let mut sets = vec![
            Dataset::default()
                .data(&cursor)
                .marker(Marker::Custom(CURSOR_GLYPH))
                .graph_type(GraphType::Line)
                .style(Style::new().add_modifier(ratatui::style::Modifier::DIM)),
        ];
        let drawn = |t: &&super::tracks::Track| t.sampled.is_ok();
        for track in self.tracks.tracks.iter().filter(drawn) {
            if let (Method::Lerp, Ok(sampled)) = (track.method, &track.sampled) {
                sets.push(
                    Dataset::default()
                        .data(&sampled.norm)
                        .marker(Marker::Custom(style::NORM_GLYPH))
                        .graph_type(GraphType::Line)
                        .style(style::norm(self.colors)),
                );
            }
        }
        sets.extend(
            self.on_top_first()
                .into_iter()
                .rev()
                .filter_map(|t| self.speed_line(t)),
        );
        self.chart(sets, top).render(area, buf);
        self.take_turns(area, top, buf);
        let keys = self.tracks.end.round().max(0.0) as usize;
        let every = keys.div_ceil(usize::from(area.width / 6).max(1)).max(1);
        self.inner_labels(area, keys, every, buf);
        if self.ascii {
            ascii_axes(area, buf);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::quat::from_axis_angle;
    use glam::{DQuat, DVec3};

    #[test]
    fn the_selected_line_is_drawn_over_the_others() {
        let keys: Vec<DQuat> = [0.0, 2.8, 5.6, 6.0]
            .iter()
            .map(|&a| from_axis_angle(DVec3::new(1.0, 2.0, 0.5), a).unwrap())
            .collect();
        let tracks = Tracks::compute(&keys, &Method::ALL, true, DVec3::X);
        let area = Rect::new(0, 0, 60, 8);
        let count = |selected: Method, of: Method| {
            let mut buf = Buffer::empty(area);
            let chart = SpeedChart {
                tracks: &tracks,
                s: 0.0,
                selected,
                colors: false,
                ascii: true,
            };
            (&chart).render(area, &mut buf);
            let glyph = style::glyph(of).to_string();
            buf.content().iter().filter(|c| c.symbol() == glyph).count()
        };
        let mut more = 0;
        for m in [Method::Lerp, Method::Slerp, Method::Squad] {
            for other in [Method::Lerp, Method::Slerp, Method::Squad] {
                assert!(count(m, m) >= count(other, m), "{m:?} under {other:?}");
                more += usize::from(count(m, m) > count(other, m));
            }
        }
        assert!(more > 0, "no line was ever hidden: the test shows nothing");
    }

    /// The SQUAD lesson's case: even keys about z, where SLERP's flat steps, LERP's small
    /// humps and SQUAD's line fall on the same rows. Each line shows in every run of three
    /// cells it passes through, whichever method is selected, and the selected one on at
    /// least half of its cells.
    #[test]
    fn a_line_under_another_still_shows_along_it() {
        let keys: Vec<DQuat> = [0.0, 1.05, 2.1, 3.15]
            .iter()
            .map(|&a| from_axis_angle(DVec3::Z, a).unwrap())
            .collect();
        let tracks = Tracks::compute(&keys, &Method::ALL[..3], true, DVec3::X);
        for (w, h) in [(30, 7), (62, 11)] {
            let area = Rect::new(0, 0, w, h);
            let render = |selected: Method, only: Option<Method>| {
                let picked = Tracks {
                    tracks: tracks
                        .tracks
                        .iter()
                        .filter(|t| only.is_none_or(|m| m == t.method))
                        .cloned()
                        .collect(),
                    ..tracks.clone()
                };
                let mut buf = Buffer::empty(area);
                let chart = SpeedChart {
                    tracks: &picked,
                    s: 0.0,
                    selected,
                    colors: false,
                    ascii: true,
                };
                (&chart).render(area, &mut buf);
                buf
            };
            for selected in [Method::Lerp, Method::Slerp, Method::Squad] {
                let all = render(selected, None);
                let mut hidden_somewhere = false;
                for m in [Method::Lerp, Method::Slerp, Method::Squad] {
                    let glyph = style::glyph(m).to_string();
                    let alone = render(selected, Some(m));
                    let (mut own, mut shown) = (0, 0);
                    for y in 0..h {
                        let mut run = Vec::new();
                        for x in 0..=w {
                            if x < w && alone[(x, y)].symbol() == glyph {
                                run.push(x);
                                continue;
                            }
                            let seen = run.iter().filter(|&&x| all[(x, y)].symbol() == glyph);
                            let seen = seen.count();
                            hidden_somewhere |= seen < run.len();
                            assert!(
                                run.len() < 3 || seen > 0,
                                "{m:?} hidden on row {y} at {run:?} ({w}x{h}, {selected:?} selected)"
                            );
                            own += run.len();
                            shown += seen;
                            run.clear();
                        }
                    }
                    if m == selected {
                        assert!(2 * shown >= own, "{m:?}: {shown} of {own} cells");
                    }
                }
                assert!(hidden_somewhere, "no lines overlap: the test shows nothing");
            }
        }
    }

    #[test]
    fn the_x_labels_sit_on_their_s() {
        let keys: Vec<DQuat> = [0.0, 1.0, 2.0, 3.0]
            .iter()
            .map(|&a| from_axis_angle(DVec3::Z, a).unwrap())
            .collect();
        let tracks = Tracks::compute(&keys, &[Method::Slerp], true, DVec3::X);
        for width in [36, 47, 60, 80, 137] {
            for k in [1.0, 2.0] {
                let area = Rect::new(0, 0, width, 8);
                let mut buf = Buffer::empty(area);
                let chart = SpeedChart {
                    tracks: &tracks,
                    s: k,
                    selected: Method::Slerp,
                    colors: false,
                    ascii: false,
                };
                (&chart).render(area, &mut buf);
                let label = (k as u8 + b'0') as char;
                let column = |y: u16, c: char| {
                    (0..width).find(|&x| buf[(x, y)].symbol() == c.to_string().as_str())
                };
                let cursor = column(0, CURSOR_GLYPH).expect("the cursor line");
                assert_eq!(column(7, label), Some(cursor), "s = {k} at width {width}");
                assert_eq!(column(6, '┴'), column(7, '1'), "the tick at key 1");
            }
        }
    }

    #[test]
    fn every_line_is_drawn_with_its_glyph() {
        let keys: Vec<DQuat> = [0.0, 2.8, 5.6, 6.0]
            .iter()
            .map(|&a| from_axis_angle(DVec3::new(1.0, 2.0, 0.5), a).unwrap())
            .collect();
        let tracks = Tracks::compute(&keys, &Method::ALL, true, DVec3::X);
        let area = Rect::new(0, 0, 60, 12);
        let mut buf = Buffer::empty(area);
        let chart = SpeedChart {
            tracks: &tracks,
            s: 1.5,
            selected: Method::Slerp,
            colors: false,
            ascii: true,
        };
        (&chart).render(area, &mut buf);
        let text: String = buf.content().iter().map(|c| c.symbol()).collect();
        for c in ['~', 'o', '*', '.', '|'] {
            assert!(text.contains(c), "no {c:?} in {text}");
        }
        assert!(text.is_ascii(), "{text}");
        assert!(chart.y_top() >= 1.0 && chart.y_top() <= MAX_SPEED_SHOWN);
        // Too small, or nothing to show: no panic.
        (&chart).render(Rect::new(0, 0, 3, 2), &mut buf);
        let none = Tracks::compute(&[], &Method::ALL, true, DVec3::X);
        let empty = SpeedChart {
            tracks: &none,
            s: f64::NAN,
            selected: Method::Lerp,
            colors: true,
            ascii: false,
        };
        (&empty).render(area, &mut buf);
    }
}
