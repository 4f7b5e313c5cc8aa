//! Animations written from model frames: every frame present, the file replaced atomically,
//! and chain widths comparable from frame to frame.

use image::AnimationDecoder;
use shearbox_render::{ForceChain, GifOptions, ModelFrame, RenderError, ViewWindow, write_gif};

fn frame_with_force(force_n: f64) -> ModelFrame {
    ModelFrame {
        view: Some(ViewWindow::new(0.0, 0.0, 10.0, 10.0)),
        forces: vec![ForceChain {
            a: [1.0, 5.0],
            b: [9.0, 5.0],
            force_n,
        }],
        ..Default::default()
    }
}

#[test]
fn gif_of_frames_has_every_frame_and_a_shared_force_scale() {
    let dir = std::env::temp_dir().join(format!("shearbox-render-anim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("shear.gif");
    let frames: Vec<ModelFrame> = [10.0, 40.0, 20.0]
        .into_iter()
        .map(frame_with_force)
        .collect();
    let mut bytes = Vec::new();
    write_gif(&mut bytes, &frames, 160, 120, &GifOptions::default()).unwrap();
    std::fs::write(&path, &bytes).unwrap();

    let file = std::io::BufReader::new(std::fs::File::open(&path).unwrap());
    let decoded = image::codecs::gif::GifDecoder::new(file).unwrap();
    let frames = decoded.into_frames().collect_frames().unwrap();
    assert_eq!(frames.len(), 3);
    // The 10 N chain of frame 0 is drawn thinner than the 40 N chain of frame 1, because
    // both are scaled to the largest force of the whole series.
    let ink = |k: usize| {
        let buf = frames[k].buffer();
        (0..buf.height())
            .filter(|&y| buf.get_pixel(80, y)[0] < 128)
            .count()
    };
    assert!(ink(0) < ink(1), "{} vs {}", ink(0), ink(1));
    assert_eq!(frames[0].buffer().dimensions(), (160, 120));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn empty_animation_is_an_error() {
    // (That no file is left behind is the writer's job: `shearbox::output::AtomicFile`.)
    let err = write_gif(std::io::sink(), &[], 100, 100, &GifOptions::default()).unwrap_err();
    assert!(matches!(err, RenderError::EmptyAnimation), "{err}");
}
