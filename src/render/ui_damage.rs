//! Damage between two frames of the panels' kept layer ([`super::ui_layer`]): which pixels
//! can differ, and which triangles draw them again.
//!
//! The layer's triangles are compared, as drawn (corners, clip, texture), with the ones
//! the texture holds: the unchanged run at the start and at the end is skipped, and the
//! pixels the rest can touch, before or after, are the damage. A pixel outside it meets
//! the same fragments in the same order as last frame, so it keeps its colour; inside it
//! the layer is cleared and drawn again from the triangles that reach it, in order.

use super::{UiDraw, UiVertex};

/// One triangle as the painter draws it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct DrawnTriangle {
    corners: [UiVertex; 3],
    scissor: [u32; 4],
    texture: u64,
    plain: bool,
}

/// A rectangle of pixels, `min` inclusive and `max` exclusive, never empty.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct PxRect {
    pub(super) min: [u32; 2],
    pub(super) max: [u32; 2],
}

impl PxRect {
    /// The whole of a target of `size` pixels; `None` when it has no pixels.
    pub(super) fn whole(size: [u32; 2]) -> Option<Self> {
        Self::new([0, 0], size)
    }

    fn new(min: [u32; 2], max: [u32; 2]) -> Option<Self> {
        (max[0] > min[0] && max[1] > min[1]).then_some(Self { min, max })
    }

    /// `[x, y, width, height]`: a scissor.
    pub(super) fn scissor(self) -> [u32; 4] {
        let [x, y] = self.min;
        [x, y, self.max[0] - x, self.max[1] - y]
    }

    fn of_scissor([x, y, w, h]: [u32; 4]) -> Option<Self> {
        Self::new([x, y], [x.saturating_add(w), y.saturating_add(h)])
    }

    fn intersect(self, other: Self) -> Option<Self> {
        Self::new(
            [self.min[0].max(other.min[0]), self.min[1].max(other.min[1])],
            [self.max[0].min(other.max[0]), self.max[1].min(other.max[1])],
        )
    }

    fn union(self, other: Self) -> Self {
        Self {
            min: [self.min[0].min(other.min[0]), self.min[1].min(other.min[1])],
            max: [self.max[0].max(other.max[0]), self.max[1].max(other.max[1])],
        }
    }
}

/// The triangles of `draws` in drawing order, corners resolved; `None` when an index
/// names no vertex (such a frame is drawn as it comes, not kept).
pub(super) fn triangles(
    draws: &[UiDraw],
    vertices: &[UiVertex],
    indices: &[u32],
) -> Option<Vec<DrawnTriangle>> {
    let count = draws.iter().map(|d| d.indices.len() / 3).sum();
    let mut out = Vec::with_capacity(count);
    for draw in draws {
        let range = indices.get(draw.indices.start as usize..draw.indices.end as usize)?;
        for tri in range.chunks_exact(3) {
            let corner = |i: u32| {
                let at = i64::from(i) + i64::from(draw.base_vertex);
                usize::try_from(at)
                    .ok()
                    .and_then(|at| vertices.get(at))
                    .copied()
            };
            out.push(DrawnTriangle {
                corners: [corner(tri[0])?, corner(tri[1])?, corner(tri[2])?],
                scissor: draw.scissor,
                texture: draw.texture,
                plain: draw.plain,
            });
        }
    }
    Some(out)
}

/// The pixels `t` can touch in a target of `size`: its corners' box, a pixel wider on
/// every side, within its scissor. A corner that is not a finite number gives its
/// whole scissor.
fn footprint(t: &DrawnTriangle, pixels_per_point: f32, size: [u32; 2]) -> Option<PxRect> {
    let clip = PxRect::of_scissor(t.scissor)?.intersect(PxRect::whole(size)?)?;
    let xs = t.corners.map(|c| c.pos[0] * pixels_per_point);
    let ys = t.corners.map(|c| c.pos[1] * pixels_per_point);
    if xs.iter().chain(&ys).any(|v| !v.is_finite()) {
        return Some(clip);
    }
    let low = |v: [f32; 3]| (v[0].min(v[1]).min(v[2]).floor() - 1.0).max(0.0) as u32;
    let high = |v: [f32; 3]| (v[0].max(v[1]).max(v[2]).ceil() + 1.0).max(0.0) as u32;
    PxRect::new([low(xs), low(ys)], [high(xs), high(ys)])?.intersect(clip)
}

/// The pixels that differ between a layer drawn from `old` and one drawn from `new`, at
/// most: everything the triangles between their common start and common end can touch,
/// in either list. `None` when the lists are the same.
pub(super) fn changed(
    old: &[DrawnTriangle],
    new: &[DrawnTriangle],
    pixels_per_point: f32,
    size: [u32; 2],
) -> Option<PxRect> {
    let start = old.iter().zip(new).take_while(|(a, b)| a == b).count();
    let room = old.len().min(new.len()) - start;
    let end = old
        .iter()
        .rev()
        .zip(new.iter().rev())
        .take(room)
        .take_while(|(a, b)| a == b)
        .count();
    let differing = old[start..old.len() - end]
        .iter()
        .chain(&new[start..new.len() - end]);
    differing
        .filter_map(|t| footprint(t, pixels_per_point, size))
        .reduce(PxRect::union)
}

/// The draws that repaint `rect` of a layer drawn from `draws`: each draw's triangles
/// that can touch `rect`, in order, as indices with the base vertex added, clipped to
/// `rect`. Triangles whose corners are missing are left out (see [`triangles`]).
pub(super) fn draws_within(
    draws: &[UiDraw],
    triangles: &[DrawnTriangle],
    indices: &[u32],
    rect: PxRect,
    (pixels_per_point, size): (f32, [u32; 2]),
) -> (Vec<u32>, Vec<UiDraw>) {
    let mut out_indices = Vec::new();
    let mut out_draws = Vec::new();
    let mut next = triangles.iter();
    for draw in draws {
        let range = indices
            .get(draw.indices.start as usize..draw.indices.end as usize)
            .unwrap_or_default();
        let clip = PxRect::of_scissor(draw.scissor).and_then(|s| s.intersect(rect));
        let start = out_indices.len();
        for (tri, drawn) in range.chunks_exact(3).zip(next.by_ref()) {
            let reaches = footprint(drawn, pixels_per_point, size)
                .and_then(|f| f.intersect(rect))
                .is_some();
            if clip.is_some() && reaches {
                let absolute = tri.iter().map(|i| {
                    u32::try_from(i64::from(*i) + i64::from(draw.base_vertex)).unwrap_or(0)
                });
                out_indices.extend(absolute);
            }
        }
        if let (Some(clip), Ok(s), Ok(e)) =
            (clip, u32::try_from(start), u32::try_from(out_indices.len()))
            && e > s
        {
            out_draws.push(UiDraw {
                indices: s..e,
                base_vertex: 0,
                texture: draw.texture,
                scissor: clip.scissor(),
                plain: draw.plain,
            });
        }
    }
    (out_indices, out_draws)
}

/// `area` less `holes`, as disjoint rectangles: what is left of a copy when later draws
/// cover the holes.
pub(super) fn without(area: PxRect, holes: &[PxRect]) -> Vec<PxRect> {
    let mut left = vec![area];
    for hole in holes {
        left = left
            .into_iter()
            .flat_map(|r| match r.intersect(*hole) {
                None => vec![r],
                Some(h) => [
                    // Above and below the hole, full width; beside it, its height.
                    PxRect::new(r.min, [r.max[0], h.min[1]]),
                    PxRect::new([r.min[0], h.max[1]], r.max),
                    PxRect::new([r.min[0], h.min[1]], [h.min[0], h.max[1]]),
                    PxRect::new([h.max[0], h.min[1]], [r.max[0], h.max[1]]),
                ]
                .into_iter()
                .flatten()
                .collect(),
            })
            .collect();
    }
    left
}

/// `rect` (`[x, y, width, height]`) less `margin` pixels on every side, if anything is
/// left.
pub(super) fn shrunk(rect: [u32; 4], margin: u32) -> Option<PxRect> {
    let r = PxRect::of_scissor(rect)?;
    PxRect::new(
        [
            r.min[0].saturating_add(margin),
            r.min[1].saturating_add(margin),
        ],
        [
            r.max[0].saturating_sub(margin),
            r.max[1].saturating_sub(margin),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vertex(x: f32, y: f32) -> UiVertex {
        UiVertex {
            pos: [x, y],
            uv: [0.0, 0.0],
            color: 0xffff_ffff,
        }
    }

    /// Three 10-point squares' worth of triangles in one draw at x = 0, 20, 40 (y 0..10),
    /// clipped to the whole 64 × 16 target.
    fn frame(color_of_middle: u32) -> (Vec<UiVertex>, Vec<u32>, Vec<UiDraw>) {
        let mut vertices = Vec::new();
        for (k, x) in [0.0, 20.0, 40.0].into_iter().enumerate() {
            for (dx, dy) in [(0.0, 0.0), (10.0, 0.0), (0.0, 10.0)] {
                let mut v = vertex(x + dx, dy);
                if k == 1 {
                    v.color = color_of_middle;
                }
                vertices.push(v);
            }
        }
        let indices: Vec<u32> = (0..9).collect();
        let draws = vec![UiDraw {
            indices: 0..9,
            base_vertex: 0,
            texture: 0,
            scissor: [0, 0, 64, 16],
            plain: true,
        }];
        (vertices, indices, draws)
    }

    fn tris(f: &(Vec<UiVertex>, Vec<u32>, Vec<UiDraw>)) -> Vec<DrawnTriangle> {
        triangles(&f.2, &f.0, &f.1).expect("in range")
    }

    #[test]
    fn the_same_triangles_change_nothing() {
        let a = tris(&frame(1));
        assert_eq!(changed(&a, &a, 1.0, [64, 16]), None);
    }

    #[test]
    fn a_changed_triangle_dirties_its_box_a_pixel_wider() {
        let (a, b) = (tris(&frame(1)), tris(&frame(2)));
        // The middle triangle spans x 20..30, y 0..10: one pixel more on each side, kept
        // inside the target.
        let want = PxRect {
            min: [19, 0],
            max: [31, 11],
        };
        assert_eq!(changed(&a, &b, 1.0, [64, 16]), Some(want));
        // At 2 px a point, in pixels.
        let want2 = PxRect {
            min: [39, 0],
            max: [61, 16],
        };
        assert_eq!(changed(&a, &b, 2.0, [64, 16]), Some(want2));
    }

    #[test]
    fn an_inserted_triangle_dirties_only_itself_and_a_removed_one_its_old_place() {
        let a = tris(&frame(1));
        let mut b = a.clone();
        let mut extra = a[2];
        extra.corners = [vertex(50.0, 2.0), vertex(54.0, 2.0), vertex(50.0, 6.0)];
        b.insert(2, extra);
        let want = PxRect {
            min: [49, 1],
            max: [55, 7],
        };
        assert_eq!(changed(&a, &b, 1.0, [64, 16]), Some(want));
        assert_eq!(changed(&b, &a, 1.0, [64, 16]), Some(want));
    }

    #[test]
    fn a_clip_bounds_what_a_triangle_can_touch_and_a_bad_corner_takes_its_clip() {
        let a = tris(&frame(1));
        let mut b = a.clone();
        b[1].scissor = [22, 2, 4, 4];
        // Old footprint 19..31 × 0..11, new one within its scissor: the union.
        assert_eq!(
            changed(&a, &b, 1.0, [64, 16]),
            Some(PxRect {
                min: [19, 0],
                max: [31, 11]
            })
        );
        let mut c = a.clone();
        c[1].corners[0].pos[0] = f32::NAN;
        // The whole clip (the target).
        assert_eq!(
            changed(&a, &c, 1.0, [64, 16]),
            Some(PxRect {
                min: [0, 0],
                max: [64, 16]
            })
        );
    }

    #[test]
    fn only_the_triangles_that_reach_the_rect_are_drawn_again_in_order() {
        let f = frame(1);
        let t = tris(&f);
        let rect = PxRect {
            min: [19, 0],
            max: [31, 11],
        };
        let (indices, draws) = draws_within(&f.2, &t, &f.1, rect, (1.0, [64, 16]));
        assert_eq!(indices, [3, 4, 5]);
        assert_eq!(draws.len(), 1);
        assert_eq!(draws[0].indices, 0..3);
        assert_eq!(draws[0].scissor, [19, 0, 12, 11]);
        // A base vertex is folded into the indices.
        let (mut vertices, indices, mut draws) = frame(1);
        vertices.splice(0..0, [vertex(0.0, 0.0), vertex(0.0, 0.0)]);
        draws[0].base_vertex = 2;
        let moved = triangles(&draws, &vertices, &indices).expect("in range");
        assert_eq!(moved, t);
        let whole = PxRect::whole([64, 16]).expect("a target");
        let (all, _) = draws_within(&draws, &moved, &indices, whole, (1.0, [64, 16]));
        assert_eq!(all, (2..11).collect::<Vec<u32>>());
    }

    fn area(rects: &[PxRect]) -> u64 {
        rects
            .iter()
            .map(|r| u64::from(r.max[0] - r.min[0]) * u64::from(r.max[1] - r.min[1]))
            .sum()
    }

    #[test]
    fn a_copy_less_its_holes_covers_every_other_pixel_once() {
        let whole = PxRect::whole([100, 80]).expect("a target");
        let view = shrunk([30, 10, 60, 50], 1).expect("a hole");
        assert_eq!(
            view,
            PxRect {
                min: [31, 11],
                max: [89, 59]
            }
        );
        let two = [view, shrunk([0, 70, 100, 20], 0).expect("a hole")];
        for holes in [&two[..1], &two[..], &[][..]] {
            let left = without(whole, holes);
            // Pixel by pixel: in exactly one piece when outside every hole, else none.
            for y in 0..80 {
                for x in 0..100 {
                    let inside = |r: &PxRect| {
                        (r.min[0]..r.max[0]).contains(&x) && (r.min[1]..r.max[1]).contains(&y)
                    };
                    let pieces = left.iter().filter(|r| inside(r)).count();
                    let holed = holes.iter().any(inside);
                    assert_eq!(pieces, usize::from(!holed), "({x}, {y}) with {holes:?}");
                }
            }
        }
        assert_eq!(area(&without(whole, &two[..1])), 8000 - 58 * 48);
        assert_eq!(without(whole, &[whole]), []);
        assert_eq!(shrunk([5, 5, 2, 2], 1), None);
    }

    #[test]
    fn an_index_past_the_vertices_is_not_kept() {
        let (vertices, mut indices, draws) = frame(1);
        indices[4] = 99;
        assert!(triangles(&draws, &vertices, &indices).is_none());
    }
}
