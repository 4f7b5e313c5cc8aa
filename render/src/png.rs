//! PNG encoding and atomic file writes. Every image this crate makes is opaque (white
//! background), so PNGs are written as RGB8 when possible: a quarter smaller and faster.

use std::fs::{self, File};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use image::{ExtendedColorType, ImageEncoder};

use crate::error::{RenderError, Result, check_size};
use crate::image::Image;

/// Encodes an image as PNG; RGB8 if every pixel is opaque, RGBA8 otherwise.
pub fn encode_png(image: &Image) -> Result<Vec<u8>> {
    check_size(image.width, image.height)?;
    let expected = 4 * image.width as usize * image.height as usize;
    if image.rgba.len() != expected {
        return Err(RenderError::InvalidParameter {
            field: "rgba.len()",
            value: image.rgba.len().to_string(),
            reason: "must equal 4 x width x height",
        });
    }
    let opaque = image.rgba.chunks_exact(4).all(|p| p[3] == 255);
    let mut out = Vec::new();
    let encoder =
        PngEncoder::new_with_quality(&mut out, CompressionType::Fast, FilterType::Adaptive);
    let result = if opaque {
        let rgb: Vec<u8> = image
            .rgba
            .chunks_exact(4)
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect();
        encoder.write_image(&rgb, image.width, image.height, ExtendedColorType::Rgb8)
    } else {
        encoder.write_image(
            &image.rgba,
            image.width,
            image.height,
            ExtendedColorType::Rgba8,
        )
    };
    result.map_err(|e| RenderError::Encode {
        format: "PNG",
        message: e.to_string(),
    })?;
    Ok(out)
}

/// Writes `bytes` to `path` through a temporary file in the same directory and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut file = AtomicFile::create(path)?;
    file.write_all(bytes).map_err(|source| RenderError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    file.commit()
}

/// A file being written under a temporary name; `commit` renames it into place, dropping it
/// uncommitted removes it. Used by the PNG writer and the streaming GIF writer.
pub struct AtomicFile {
    target: PathBuf,
    temp: PathBuf,
    file: Option<File>,
}

/// Distinguishes temporary names of concurrent writers within one process.
static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

impl AtomicFile {
    pub fn create(target: &Path) -> Result<AtomicFile> {
        let io_err = |source| RenderError::Io {
            path: target.to_path_buf(),
            source,
        };
        let name = target.file_name().ok_or_else(|| {
            io_err(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                "path has no file name",
            ))
        })?;
        let n = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
        let temp_name = format!(".{}.{}.{n}.tmp", name.to_string_lossy(), std::process::id());
        let temp = target.with_file_name(temp_name);
        let file = File::create(&temp).map_err(|source| RenderError::Io {
            path: temp.clone(),
            source,
        })?;
        Ok(AtomicFile {
            target: target.to_path_buf(),
            temp,
            file: Some(file),
        })
    }

    /// Flushes to disk and renames over the target.
    pub fn commit(mut self) -> Result<()> {
        if let Some(file) = self.file.take() {
            file.sync_all().map_err(|source| RenderError::Io {
                path: self.temp.clone(),
                source,
            })?;
        }
        fs::rename(&self.temp, &self.target).map_err(|source| RenderError::Io {
            path: self.target.clone(),
            source,
        })
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match self.file.as_mut() {
            Some(f) => f.write(buf),
            None => Err(std::io::Error::other("file already committed")),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match self.file.as_mut() {
            Some(f) => f.flush(),
            None => Ok(()),
        }
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        // Still open means `commit` never ran: leave no temporary file behind.
        if self.file.take().is_some() {
            let _ = fs::remove_file(&self.temp);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::Color;

    #[test]
    fn atomic_write_leaves_only_the_target() {
        let dir = std::env::temp_dir().join(format!("shearbox-render-png-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.png");
        let img = Image::filled(3, 2, Color::WHITE).unwrap();
        img.write_png(&path).unwrap();
        let names: Vec<_> = fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("a.png")]);
        let decoded = image::load_from_memory(&fs::read(&path).unwrap()).unwrap();
        assert_eq!((decoded.width(), decoded.height()), (3, 2));
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn write_into_missing_directory_is_an_error_naming_the_path() {
        let img = Image::filled(1, 1, Color::WHITE).unwrap();
        let err = img
            .write_png("/nonexistent-shearbox-dir/x.png")
            .unwrap_err()
            .to_string();
        assert!(err.contains("nonexistent-shearbox-dir"), "{err}");
    }

    #[test]
    fn inconsistent_buffer_is_an_error() {
        let img = Image {
            width: 2,
            height: 2,
            rgba: vec![0; 3],
        };
        assert!(encode_png(&img).is_err());
    }
}
