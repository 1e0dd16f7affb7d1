//! Funnels of a segment source (`../shared/research/verdict-design.md` §1.2): the shortest
//! path map of a diagonal e inside the part of P beyond it, propagated triangle by triangle
//! through the dual tree.
//!
//! A funnel on a diagonal d = (u, v) (the triangle beyond d on the left of u → v) is a list of
//! sites σ_0 = u, …, σ_m = v and m boundary rays; ray k separates σ_{k−1} (u's side) from
//! σ_k (v's side). A point site `(c, g)` has value `|p − c| + g`; the line site has value
//! `(n·p − k)/|n|`, the distance to e's line. Every ray has a rational origin and a rational
//! direction, so locating a rational point is a few rational orientation tests, and every value
//! at a rational point is a `SqrtSum` (K1).

use crate::exact::predicates::orient2d_rational;
use crate::exact::rational as rat;
use crate::exact::{NonNegative, Rational, Sign, SqrtSum};
use crate::geom::curve::QPoint;

/// An index into a field's site arena.
pub type SiteId = u32;

/// What a site measures.
#[derive(Clone, Debug)]
pub enum SiteKind {
    /// `|p − c| + g`: a vertex of P (a bend of the geodesic, or an endpoint of e with g = 0).
    Point {
        vertex: usize,
        c: QPoint,
        g: SqrtSum,
    },
    /// `(n·p − k)/|n|`: the perpendicular distance to e's line; n points away from the
    /// source, `k = n·e_0`.
    Line {
        n: QPoint,
        k: Rational,
        /// `1/|n|²` (0 only for a degenerate e), so the value is `(n·p − k)·√(1/|n|²)`; ≥ 0
        /// by its type, so the root never fails.
        inv_n2: NonNegative,
    },
}

/// A site and the site it was created from (the chain of parents is the geodesic).
#[derive(Clone, Debug)]
pub struct Site {
    pub kind: SiteKind,
    pub parent: Option<SiteId>,
}

impl Site {
    /// The site's value at a rational point.
    pub fn value(&self, p: &QPoint) -> SqrtSum {
        match &self.kind {
            // `sqrt` of a square folds to a rational.
            SiteKind::Point { c, g, .. } => dist2_nn(p, c).sqrt() + g,
            SiteKind::Line { n, k, inv_n2 } => inv_n2.scaled_sqrt(dot(n, p) - k),
        }
    }
}

impl SiteKind {
    /// For the line site, the constant K of its level line `n·p = K` at level c:
    /// `K = k + c·|n|`. `None` for a point site.
    pub fn line_level(&self, c: &SqrtSum) -> Option<SqrtSum> {
        match self {
            SiteKind::Line { k, inv_n2, .. } => {
                let norm = inv_n2.positive()?.recip().sqrt();
                Some(SqrtSum::from_rational(k.clone()) + c * &norm)
            }
            _ => None,
        }
    }
}

/// A boundary ray: `origin + t·dir`, t >= 0.
#[derive(Clone, Debug)]
pub struct Ray {
    pub origin: QPoint,
    pub dir: QPoint,
    /// The side of a point on the ray's line *behind* the origin. The ray leaves the site
    /// created at its origin away from that site's parent, so the segment back to the parent
    /// (and beyond) is seen from the parent: those points take the parent's side. Without
    /// this, a diagonal lying on the line of a ray (a vertex seen exactly along a diagonal)
    /// sends its endpoint to the wrong site.
    pub behind: Sign,
}

impl Ray {
    /// Negative when p is on the right of the ray (the v side of a funnel), Positive on the
    /// left (u's side), Zero on the ray itself.
    fn side(&self, p: &QPoint) -> Sign {
        let tip = [
            &self.origin[0] + &self.dir[0],
            &self.origin[1] + &self.dir[1],
        ];
        match orient2d_rational(&self.origin, &tip, p) {
            Sign::Zero
                if dot(&sub(p, &self.origin), &self.dir) < Rational::from_integer(0.into()) =>
            {
                self.behind
            }
            s => s,
        }
    }
}

/// Sites from u's side to v's side, and the rays between them.
#[derive(Clone, Debug)]
pub struct Funnel {
    pub sites: Vec<SiteId>,
    pub rays: Vec<Ray>,
}

impl Funnel {
    /// The position of the site whose region holds p (p beyond the funnel's diagonal). On a
    /// ray, either neighbour is right (their values agree there); the u-side one is chosen.
    pub fn locate(&self, p: &QPoint) -> usize {
        // Rays do not cross beyond the diagonal (they bound the regions of a shortest path
        // map), so "p is strictly on the v side of ray k" holds for a prefix of the rays.
        self.rays.partition_point(|r| r.side(p) == Sign::Negative)
    }
}

impl Funnel {
    /// The segment [a, b] (beyond the funnel's diagonal) cut where it crosses the rays:
    /// pieces `(s0, s1, site id)` in the parameter s of `a + s(b − a)`, each held by one site
    /// (located at the piece's midpoint). The ends are rational, the rays being rational.
    pub fn pieces_along(&self, a: &QPoint, b: &QPoint) -> Vec<(Rational, Rational, SiteId)> {
        let zero = Rational::from_integer(0.into());
        let one = Rational::from_integer(1.into());
        let d = sub(b, a);
        let mut cuts = vec![zero.clone(), one.clone()];
        for r in &self.rays {
            // origin + t·dir = a + s d: s = cross(origin − a, dir) / cross(d, dir).
            let den = &d[0] * &r.dir[1] - &d[1] * &r.dir[0];
            if den == zero {
                continue;
            }
            let w = sub(&r.origin, a);
            let s = (&w[0] * &r.dir[1] - &w[1] * &r.dir[0]) / &den;
            if s > zero && s < one {
                cuts.push(s);
            }
        }
        cuts.sort();
        cuts.dedup();
        cuts.windows(2)
            .map(|w| {
                let m = (&w[0] + &w[1]) / Rational::from_integer(2.into());
                let mid = [&a[0] + &m * &d[0], &a[1] + &m * &d[1]];
                (w[0].clone(), w[1].clone(), self.sites[self.locate(&mid)])
            })
            .collect()
    }
}

// Through `exact::rational` (cross-cancelling products, Henrici sums, Lehmer gcd): these
// run under every exact distance, and num-rational's binary gcd dominated them.
pub(crate) fn dot(a: &QPoint, b: &QPoint) -> Rational {
    rat::add(&rat::mul(&a[0], &b[0]), &rat::mul(&a[1], &b[1]))
}

pub(crate) fn sub(a: &QPoint, b: &QPoint) -> QPoint {
    [rat::sub(&a[0], &b[0]), rat::sub(&a[1], &b[1])]
}

pub(crate) fn dist2(a: &QPoint, b: &QPoint) -> Rational {
    let d = sub(a, b);
    dot(&d, &d)
}

/// [`dist2`] as a [`NonNegative`] (the same value), whose root cannot fail.
pub(crate) fn dist2_nn(a: &QPoint, b: &QPoint) -> NonNegative {
    NonNegative::distance2(b, a)
}

/// The initial funnel of the segment source e = (u, v) (the triangle beyond on the left of
/// u → v): `[u (g = 0), LINE(e), v (g = 0)]` with the perpendiculars at u and v. The three new
/// sites are pushed on `arena`.
pub fn initial(arena: &mut Vec<Site>, ui: usize, u: &QPoint, vi: usize, v: &QPoint) -> Funnel {
    let d = sub(v, u);
    // Left normal of u → v: into the triangle beyond e.
    let n = [-d[1].clone(), d[0].clone()];
    let n2 = NonNegative::square_sum(&n[0], &n[1]);
    let k = dot(&n, u);
    let base = arena.len() as SiteId;
    arena.push(Site {
        kind: SiteKind::Point {
            vertex: ui,
            c: u.clone(),
            g: SqrtSum::zero(),
        },
        parent: None,
    });
    arena.push(Site {
        kind: SiteKind::Line {
            n: n.clone(),
            k,
            // e has positive length (an edge of a triangulation), so |n|² > 0; a degenerate
            // e would keep 1/|n|² = 0 (a zero line value), as `line_level` knows.
            inv_n2: match n2.positive() {
                Some(n2) => n2.recip().non_negative(),
                None => n2,
            },
        },
        parent: None,
    });
    arena.push(Site {
        kind: SiteKind::Point {
            vertex: vi,
            c: v.clone(),
            g: SqrtSum::zero(),
        },
        parent: None,
    });
    Funnel {
        sites: vec![base, base + 1, base + 2],
        rays: vec![
            // Behind these origins is the source side, never queried.
            Ray {
                origin: u.clone(),
                dir: n.clone(),
                behind: Sign::Zero,
            },
            Ray {
                origin: v.clone(),
                dir: n,
                behind: Sign::Zero,
            },
        ],
    }
}

/// Split the funnel on (u, v) at the third vertex x of the triangle beyond: the new point
/// site X = (x, f_σ(x)) with σ the site whose region holds x, and the funnels on (u, x) and
/// (x, v). The sites beyond σ on the far side fall off (they are not visible from the child
/// diagonal).
pub fn split(arena: &mut Vec<Site>, f: &Funnel, xi: usize, x: &QPoint) -> (Funnel, Funnel) {
    let i = f.locate(x);
    let parent = f.sites[i];
    let gx = arena[parent as usize].value(x);
    // The ray between σ_i and X leaves x away from σ_i (perpendicular to e for the line).
    let dir = match &arena[parent as usize].kind {
        SiteKind::Point { c, .. } => sub(x, c),
        SiteKind::Line { n, .. } => n.clone(),
    };
    let xs = arena.len() as SiteId;
    arena.push(Site {
        kind: SiteKind::Point {
            vertex: xi,
            c: x.clone(),
            g: gx,
        },
        parent: Some(parent),
    });
    let ((ux_sites, ux_rays), (xv_sites, xv_rays)) =
        split_lists(&f.sites, &f.rays, i, xs, |behind| Ray {
            origin: x.clone(),
            dir: dir.clone(),
            behind,
        });
    (
        Funnel {
            sites: ux_sites,
            rays: ux_rays,
        },
        Funnel {
            sites: xv_sites,
            rays: xv_rays,
        },
    )
}

/// The site and ray lists of the two child funnels when the site `x` (new, whose parent is
/// `sites[i]`) splits a funnel: on (u, x), X is last and its parent is on u's side (the new
/// ray's `behind` is Positive); on (x, v), X is first and its parent on v's side (Negative).
#[allow(clippy::type_complexity)]
pub(crate) fn split_lists<S: Clone, R: Clone>(
    sites: &[S],
    rays: &[R],
    i: usize,
    x: S,
    ray: impl Fn(Sign) -> R,
) -> ((Vec<S>, Vec<R>), (Vec<S>, Vec<R>)) {
    let mut ux_sites = sites[..=i].to_vec();
    ux_sites.push(x.clone());
    let mut ux_rays = rays[..i].to_vec();
    ux_rays.push(ray(Sign::Positive));
    let mut xv_sites = vec![x];
    xv_sites.extend_from_slice(&sites[i..]);
    let mut xv_rays = vec![ray(Sign::Negative)];
    xv_rays.extend_from_slice(&rays[i..]);
    ((ux_sites, ux_rays), (xv_sites, xv_rays))
}

/// Is every point beyond the diagonal (a, b) of this funnel at distance >= `bound`? A sound
/// lower bound: a point p beyond the diagonal has δ(p) = f_σ(p) for some site σ of the funnel,
/// and the segment from σ's centre to p crosses the diagonal, so `f_σ(p) >= g + dist(c, [a, b])`
/// (for the line site, its value is linear along the diagonal, so the smaller end value bounds
/// it). Used to stop the propagation at a radius bound R (`verdict-design.md` §1.2).
pub fn beyond_bound(arena: &[Site], f: &Funnel, a: &QPoint, b: &QPoint, bound: &SqrtSum) -> bool {
    f.sites.iter().all(|&s| {
        let site = &arena[s as usize];
        let lower = match &site.kind {
            SiteKind::Point { c, g, .. } => {
                dist2_nn(c, &super::closest_on_segment(c, a, b)).sqrt() + g
            }
            SiteKind::Line { .. } => site.value(a).min(site.value(b)),
        };
        lower >= *bound
    })
}
