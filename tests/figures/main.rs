//! Tests of the figures made from a real run (the `figures` feature): plots, model frames
//! and their SVG twins.

mod common;
mod plots;
mod snapshot;
mod svg;
