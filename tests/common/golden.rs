//! Golden-image comparison shared by the rendering tests.

use std::path::PathBuf;

fn golden_dir() -> PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

/// Pixels where some channel differs by more than 40 levels.
pub fn differing_pixels(a: &[u8], b: &[u8]) -> usize {
    a.chunks(4)
        .zip(b.chunks(4))
        .filter(|(x, y)| x.iter().zip(y.iter()).any(|(p, q)| p.abs_diff(*q) > 40))
        .count()
}

/// Compares with `tests/golden/NAME.png`: up to 1 % of pixels may differ (rasteriser
/// rounding at edges). With HYPERARC_UPDATE_GOLDEN=1 it writes the image instead.
pub fn check_golden(name: &str, rgba: &[u8], [w, h]: [u32; 2]) {
    let path = golden_dir().join(format!("{name}.png"));
    if std::env::var("HYPERARC_UPDATE_GOLDEN").as_deref() == Ok("1") {
        std::fs::create_dir_all(golden_dir()).expect("golden dir");
        image::save_buffer(&path, rgba, w, h, image::ExtendedColorType::Rgba8)
            .expect("write golden");
        return;
    }
    let golden = image::open(&path)
        .unwrap_or_else(|e| panic!("{}: {e}; run with HYPERARC_UPDATE_GOLDEN=1", path.display()))
        .to_rgba8();
    assert_eq!(golden.dimensions(), (w, h), "{name}: size");
    let differing = differing_pixels(golden.as_raw(), rgba);
    let allowed = (w * h) as usize / 100;
    if differing > allowed {
        let out = std::env::temp_dir().join(format!("hyperarc-{name}-actual.png"));
        let _ = image::save_buffer(&out, rgba, w, h, image::ExtendedColorType::Rgba8);
        panic!(
            "{name}: {differing} pixels differ from the golden image (allowed {allowed}); actual image in {}",
            out.display()
        );
    }
}
