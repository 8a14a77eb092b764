//! roadgrip-plot: the pictures the stages write, as PNG (for a quick look) and SVG (for reports):
//! line charts with linear or logarithmic axes ([`chart`]) and colour maps of a scalar field
//! on a grid ([`field`]), with the sampling of a tire cross-section's fields onto such a grid
//! ([`section`]). Text is drawn with the bundled DejaVu Sans, so no system font library
//! is needed. Files are written atomically.

pub mod chart;
pub mod field;
mod font;
mod output;
pub mod section;

pub use chart::{Chart, Mark, Series};
pub use field::FieldImage;

/// Errors of drawing or writing a picture.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    #[error("{path}: cannot draw the plot: {message}")]
    Draw { path: String, message: String },
    #[error(transparent)]
    Write(#[from] roadgrip_state::StateError),
}
