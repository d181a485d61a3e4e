//! Whether a cell faces the 4D eye: the test the shader's `cell_of` makes when back cells
//! are culled, on the CPU. Picking uses it so a culled cell cannot be pointed at; the
//! renderer uses it to leave out the draws of cells that are certainly culled.

use glam::Vec4;

use crate::math::Rot4;

/// The cosine between a cell's rotated outward normal and the direction from its rotated
/// centre toward the 4D eye (at w = 1/k; straight along +w when k ≤ 0, orthographic), as
/// the shader computes it. `centre` is in model4 (scaled by `scale` before the rotation);
/// `normal` may have any length. `None` where the centre is at the eye or the normal is
/// zero (the shader culls such a cell), or the distance to the eye is not finite (an eye
/// so far that it overflows; the projection's limits keep k far from that).
#[must_use]
pub fn eye_cosine(rot: &Rot4, centre: Vec4, normal: Vec4, scale: f32, k: f32) -> Option<f32> {
    let p = rot.rotate_f32(centre * scale);
    let n = rot.rotate_f32(normal).try_normalize()?;
    let to_eye = if k > 0.0 {
        Vec4::new(0.0, 0.0, 0.0, 1.0 / k) - p
    } else {
        Vec4::W
    };
    let e = to_eye.length();
    (e > 0.0 && e.is_finite()).then(|| n.dot(to_eye / e))
}

/// Whether a cell is culled as facing away from the 4D eye: its cosine (see
/// [`eye_cosine`]) is not above `threshold`.
#[must_use]
pub fn faces_away(cosine: Option<f32>, threshold: f32) -> bool {
    !cosine.is_some_and(|c| c > threshold)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cell_toward_the_eye_faces_it_and_one_opposite_does_not() {
        let id = Rot4::IDENTITY;
        // The cell at w = 0.5 with normal +w faces an eye at w = 2 (k = 0.5) head on.
        let toward = eye_cosine(&id, Vec4::new(0.0, 0.0, 0.0, 0.5), Vec4::W * 3.0, 1.0, 0.5);
        assert_eq!(toward, Some(1.0));
        let away = eye_cosine(&id, Vec4::new(0.0, 0.0, 0.0, -0.5), -Vec4::W, 1.0, 0.5);
        assert_eq!(away, Some(-1.0));
        assert!(!faces_away(toward, 0.0));
        assert!(faces_away(away, 0.0));
        // Orthographic: the direction is +w wherever the cell is.
        let side = eye_cosine(&id, Vec4::new(5.0, 0.0, 0.0, 0.0), Vec4::X, 1.0, 0.0);
        assert_eq!(side, Some(0.0));
        assert!(
            faces_away(side, 0.0),
            "edge-on is culled, as `>` in the shader"
        );
    }

    #[test]
    fn a_degenerate_cell_is_culled() {
        let id = Rot4::IDENTITY;
        assert_eq!(eye_cosine(&id, Vec4::W, Vec4::ZERO, 1.0, 0.5), None);
        // The centre at the eye (w = 1/k = 2).
        assert_eq!(eye_cosine(&id, Vec4::W, Vec4::W, 2.0, 0.5), None);
        assert!(faces_away(None, -1.0));
    }

    #[test]
    fn the_rotation_turns_the_normal_toward_the_eye() {
        // A quarter turn in the xw plane takes +x to +w (Rot4's plane convention: the first
        // axis toward the second).
        let r = Rot4::from_plane_angle(crate::math::Plane::Xw, std::f64::consts::FRAC_PI_2)
            .expect("a finite angle");
        let c = eye_cosine(&r, Vec4::ZERO, Vec4::X, 1.0, 0.0).expect("a normal");
        assert!((c - 1.0).abs() < 1e-6, "{c}");
    }
}
