//! Turns plain draw lists (disks, segments, polylines, text, plot series) into PNG images.
//! It knows nothing of the DEM engine: the engine's snapshot layer builds the draw list.
