//! A wireframe view of a model under a transform, with axes, ghost, rotation axis and pivot.
//!
//! The pieces, each pure: the line models (`lesson::model`), [`camera`] (orbit camera, projection,
//! cell aspect), [`raster`] (Braille/ASCII canvas and layers), [`palette`] (styles),
//! [`scene`] (what is drawn) and the [`Wireframe`] widget that ties them together.

pub mod camera;
pub mod palette;
pub mod raster;
pub mod scene;
pub mod widget;

pub use crate::lesson::model::{MODEL_NAMES, Model};
pub use camera::{OrbitCamera, Viewport};
pub use raster::{Canvas, Layer, Mode, Pen, Stroke};
pub use scene::Scene;
pub use widget::Wireframe;
