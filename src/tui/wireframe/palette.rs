//! The pens of each part of a scene, with and without colours.
//!
//! With colours: x red, y green, z blue, ghost dark gray, rotation axis magenta, pivot
//! yellow, the object bold in the terminal's own foreground. Without colours (NO_COLOR)
//! no foreground is set and the parts differ by shape and modifier instead: the ghost is
//! dotted and DIM, the rotation axis dashed, the object and all labels BOLD, and the axes
//! carry their letters `x y z` at the tips.

use glam::DVec3;
use ratatui::style::{Color, Modifier, Style};

use super::raster::{Layer, Pen};

/// A world axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    /// The three axes in order.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// The unit vector along the axis.
    pub fn unit(self) -> DVec3 {
        match self {
            Axis::X => DVec3::X,
            Axis::Y => DVec3::Y,
            Axis::Z => DVec3::Z,
        }
    }

    /// The label drawn at the axis's tip.
    pub fn label(self) -> char {
        match self {
            Axis::X => 'x',
            Axis::Y => 'y',
            Axis::Z => 'z',
        }
    }

    fn color(self) -> Color {
        match self {
            Axis::X => Color::Red,
            Axis::Y => Color::Green,
            Axis::Z => Color::LightBlue,
        }
    }
}

/// A part of a scene, which decides its layer and style.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    Axis(Axis),
    AxisLabel(Axis),
    Ghost,
    RotationAxis,
    Object,
    Pivot,
}

impl Part {
    /// The layer this part is drawn on (see [`Layer`] for which one wins a cell).
    pub fn layer(self) -> Layer {
        match self {
            Part::Axis(_) => Layer::Axes,
            Part::Ghost => Layer::Ghost,
            Part::RotationAxis => Layer::RotationAxis,
            Part::Object => Layer::Object,
            Part::AxisLabel(_) | Part::Pivot => Layer::Marker,
        }
    }

    /// The pen for this part, with colours or (for NO_COLOR) with modifiers only.
    pub fn pen(self, colors: bool) -> Pen {
        let bold = Style::new().add_modifier(Modifier::BOLD);
        let style = match (self, colors) {
            (Part::Axis(a), true) => Style::new().fg(a.color()),
            (Part::AxisLabel(a), true) => bold.fg(a.color()),
            (Part::Ghost, true) => Style::new().fg(Color::DarkGray),
            (Part::Ghost, false) => Style::new().add_modifier(Modifier::DIM),
            (Part::RotationAxis, true) => Style::new().fg(Color::Magenta),
            (Part::Pivot, true) => bold.fg(Color::Yellow),
            (Part::Object | Part::AxisLabel(_) | Part::Pivot, _) => bold,
            (Part::Axis(_) | Part::RotationAxis, false) => Style::new(),
        };
        Pen {
            layer: self.layer(),
            style,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PARTS: [Part; 8] = [
        Part::Axis(Axis::X),
        Part::Axis(Axis::Y),
        Part::Axis(Axis::Z),
        Part::AxisLabel(Axis::X),
        Part::Ghost,
        Part::RotationAxis,
        Part::Object,
        Part::Pivot,
    ];

    #[test]
    fn without_colours_no_part_sets_a_colour() {
        for part in PARTS {
            let style = part.pen(false).style;
            assert_eq!((style.fg, style.bg), (None, None), "{part:?}");
        }
    }

    #[test]
    fn with_colours_the_axes_are_red_green_blue() {
        let fg = |a| Part::Axis(a).pen(true).style.fg;
        assert_eq!(fg(Axis::X), Some(Color::Red));
        assert_eq!(fg(Axis::Y), Some(Color::Green));
        assert_eq!(fg(Axis::Z), Some(Color::LightBlue));
        let labels: String = Axis::ALL.iter().map(|a| a.label()).collect();
        assert_eq!(labels, "xyz");
        assert_eq!(Axis::ALL.map(Axis::unit), [DVec3::X, DVec3::Y, DVec3::Z]);
    }

    #[test]
    fn the_object_outranks_the_ghost_which_outranks_the_axes() {
        assert!(Part::Object.layer() > Part::RotationAxis.layer());
        assert!(Part::RotationAxis.layer() > Part::Ghost.layer());
        assert!(Part::Ghost.layer() > Part::Axis(Axis::X).layer());
        assert!(Part::Pivot.layer() > Part::Object.layer());
        for colors in [true, false] {
            assert_ne!(
                Part::Ghost.pen(colors).style,
                Part::Object.pen(colors).style
            );
        }
    }
}
