//! The screen of a private Xvfb as `xwd` (x11-apps) reads it, and the 3D view's part of
//! it: what the window tests compare.

use std::process::Command;

/// The screen as `xwd -root` writes it: the pixel rows after the header and colour map.
pub struct Screen {
    width: usize,
    height: usize,
    bytes_per_line: usize,
    bytes_per_pixel: usize,
    pixels: Vec<u8>,
}

pub fn capture(display: &str) -> Screen {
    let out = Command::new("xwd")
        .args(["-root", "-silent"])
        .env("DISPLAY", display)
        .output()
        .expect("xwd runs (x11-apps)");
    assert!(
        out.status.success(),
        "xwd: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let b = out.stdout;
    let word = |i: usize| {
        u32::from_be_bytes([b[4 * i], b[4 * i + 1], b[4 * i + 2], b[4 * i + 3]]) as usize
    };
    let (header, width, height) = (word(0), word(4), word(5));
    let (bits_per_pixel, bytes_per_line, ncolors) = (word(11), word(12), word(19));
    let start = header + 12 * ncolors;
    assert!(
        b.len() >= start + bytes_per_line * height,
        "a whole xwd image"
    );
    Screen {
        width,
        height,
        bytes_per_line,
        bytes_per_pixel: bits_per_pixel / 8,
        pixels: b[start..start + bytes_per_line * height].to_vec(),
    }
}

impl Screen {
    /// The 3D view's middle: right of the side panel, above the timeline.
    pub fn view(&self) -> Vec<[u8; 4]> {
        let (x0, x1) = (self.width * 45 / 100, self.width * 95 / 100);
        let (y0, y1) = (self.height * 10 / 100, self.height * 65 / 100);
        let mut out = Vec::new();
        for y in y0..y1 {
            for x in x0..x1 {
                let i = y * self.bytes_per_line + x * self.bytes_per_pixel;
                let mut p = [0u8; 4];
                p[..self.bytes_per_pixel.min(4)]
                    .copy_from_slice(&self.pixels[i..i + self.bytes_per_pixel.min(4)]);
                out.push(p);
            }
        }
        out
    }
}

/// Saves a view crop as a PNG in the temporary folder, to look at (xwd's 32-bit pixels
/// are blue, green, red on this byte order).
pub fn save(name: &str, s: &Screen, v: &[[u8; 4]]) {
    let w = (s.width * 95 / 100 - s.width * 45 / 100) as u32;
    let h = (v.len() as u32) / w.max(1);
    let rgb: Vec<u8> = v.iter().flat_map(|p| [p[2], p[1], p[0]]).collect();
    let _ = image::save_buffer(
        std::env::temp_dir().join(format!("hyperarc-window-{name}.png")),
        &rgb,
        w,
        h,
        image::ExtendedColorType::Rgb8,
    );
}

pub fn differing(a: &[[u8; 4]], b: &[[u8; 4]]) -> usize {
    a.iter().zip(b).filter(|(x, y)| x != y).count()
}

/// Distinct colours in the view: a drawn mesh has many, a blank window few.
pub fn colours(v: &[[u8; 4]]) -> usize {
    let mut c: Vec<[u8; 4]> = v.to_vec();
    c.sort_unstable();
    c.dedup();
    c.len()
}
