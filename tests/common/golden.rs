//! Golden-image comparison shared by the rendering tests. Each case reports on its own
//! ([`Goldens`] lists every failure of a test, not only the first), a failure writes the
//! expected, actual and difference images, and the tolerance is relative to what is drawn:
//! 1 % of the foreground (pixels that are not the background in either image), not of the
//! whole picture, where a small drawing could hide a fifth of itself.

use std::path::PathBuf;

fn golden_dir() -> PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

/// A channel difference above this counts a pixel as different (rasteriser rounding at
/// edges stays below it).
const LEVELS: u8 = 40;

/// Pixels where some channel differs by more than [`LEVELS`].
pub fn differing_pixels(a: &[u8], b: &[u8]) -> usize {
    a.chunks(4)
        .zip(b.chunks(4))
        .filter(|(x, y)| differ(x, y, LEVELS))
        .count()
}

fn differ(a: &[u8], b: &[u8], levels: u8) -> bool {
    a.iter().zip(b).any(|(p, q)| p.abs_diff(*q) > levels)
}

/// The most common pixel of an image: its background.
fn background(rgba: &[u8]) -> [u8; 4] {
    let mut counts = std::collections::HashMap::new();
    for p in rgba.chunks(4) {
        *counts.entry([p[0], p[1], p[2], p[3]]).or_insert(0usize) += 1;
    }
    counts
        .into_iter()
        .max_by_key(|&(p, n)| (n, p))
        .map_or([0; 4], |(p, _)| p)
}

/// The pixels drawn (not the background, within 12 levels) in either image.
fn foreground(expected: &[u8], actual: &[u8]) -> usize {
    let bg = background(expected);
    expected
        .chunks(4)
        .zip(actual.chunks(4))
        .filter(|(e, a)| differ(e, &bg, 12) || differ(a, &bg, 12))
        .count()
}

/// Where a failed case's images go.
fn failure_dir() -> PathBuf {
    std::env::temp_dir().join(format!("hyperarc-golden-{}", std::process::id()))
}

/// The difference image: differing pixels red, the rest the expected image dimmed.
fn diff_image(expected: &[u8], actual: &[u8]) -> Vec<u8> {
    expected
        .chunks(4)
        .zip(actual.chunks(4))
        .flat_map(|(e, a)| {
            if differ(e, a, LEVELS) {
                [255, 0, 0, 255]
            } else {
                [e[0] / 3, e[1] / 3, e[2] / 3, 255]
            }
        })
        .collect()
}

/// Why `actual` is not `expected` within the tolerance, with the expected, actual and
/// difference images written for a look; `None` when it is.
pub fn compare(name: &str, expected: &[u8], actual: &[u8], [w, h]: [u32; 2]) -> Option<String> {
    let differing = differing_pixels(expected, actual);
    let drawn = foreground(expected, actual);
    let allowed = drawn / 100;
    if differing <= allowed {
        return None;
    }
    let dir = failure_dir();
    let _ = std::fs::create_dir_all(&dir);
    let save = |suffix: &str, px: &[u8]| {
        let p = dir.join(format!("{name}-{suffix}.png"));
        let _ = image::save_buffer(&p, px, w, h, image::ExtendedColorType::Rgba8);
    };
    save("expected", expected);
    save("actual", actual);
    save("diff", &diff_image(expected, actual));
    Some(format!(
        "{name}: {differing} pixels differ (allowed {allowed}, 1 % of the {drawn} drawn); \
         {name}-expected.png, -actual.png and -diff.png are in {}",
        dir.display()
    ))
}

/// The golden comparisons of one test: each is checked, and [`Self::finish`] fails
/// listing every case that differed.
#[derive(Default)]
pub struct Goldens {
    failures: Vec<String>,
}

impl Goldens {
    /// Compares with `tests/golden/NAME.png`: up to 1 % of the foreground may differ.
    /// With HYPERARC_UPDATE_GOLDEN=1 it writes the image instead.
    pub fn check(&mut self, name: &str, rgba: &[u8], [w, h]: [u32; 2]) {
        let path = golden_dir().join(format!("{name}.png"));
        if std::env::var("HYPERARC_UPDATE_GOLDEN").as_deref() == Ok("1") {
            std::fs::create_dir_all(golden_dir()).expect("golden dir");
            image::save_buffer(&path, rgba, w, h, image::ExtendedColorType::Rgba8)
                .expect("write golden");
            return;
        }
        let golden = match image::open(&path) {
            Ok(g) => g.to_rgba8(),
            Err(e) => {
                self.failures.push(format!(
                    "{}: {e}; run with HYPERARC_UPDATE_GOLDEN=1",
                    path.display()
                ));
                return;
            }
        };
        if golden.dimensions() != (w, h) {
            self.failures.push(format!(
                "{name}: {w}×{h}, the golden image is {:?}",
                golden.dimensions()
            ));
            return;
        }
        self.failures
            .extend(compare(name, golden.as_raw(), rgba, [w, h]));
    }

    /// Records a failed check of the same test (an empty picture), listed with the rest
    /// instead of hiding them.
    pub fn fail(&mut self, why: String) {
        self.failures.push(why);
    }

    /// Fails listing every case that differed.
    pub fn finish(self) {
        assert!(
            self.failures.is_empty(),
            "{} golden case(s) failed:\n{}",
            self.failures.len(),
            self.failures.join("\n")
        );
    }
}

/// One comparison on its own (see [`Goldens::check`]).
pub fn check_golden(name: &str, rgba: &[u8], size: [u32; 2]) {
    let mut g = Goldens::default();
    g.check(name, rgba, size);
    g.finish();
}

/// The scene a golden image of `mesh` at `rot` is drawn with: the default style preset for
/// the mesh's size, the camera framed for a 320 × 200 picture as the window frames it.
pub fn preset_scene(
    mesh: &hyperarc::mesh::Mesh4,
    rot: &hyperarc::math::Rot4,
) -> hyperarc::scene::Scene {
    use hyperarc::scene::{MeshSize, Scene, StylePreset, framing};
    let mut scene = Scene {
        style: StylePreset::default_for(MeshSize::of(mesh)).style_for(MeshSize::of(mesh)),
        ..Scene::default()
    };
    scene.camera.distance =
        framing::framed_distance(mesh, rot, &scene.projection, &scene.camera, 1.6);
    scene
}
