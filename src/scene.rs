//! A validated scene (SPEC section 1): the polygon, and what the input says about the
//! triangulation, the guards, the speed ratio and the intruder's start.

use crate::error::{Error, SceneError};
use crate::exact::predicates::Containment;
use crate::exact::rational::format_rational;
use crate::exact::Rational;
use crate::geom::polygon::PolygonError;
use crate::geom::triangulate::{self, Triangulator};
use crate::geom::{Polygon, Triangulation};
use crate::io::RawScene;
use crate::limits::Limits;
use num_traits::Signed;

#[derive(Clone, Debug)]
pub struct Scene {
    pub polygon: Polygon,
    /// Diagonals given by the input (validated when the triangulation is built).
    pub diagonals: Option<Vec<[usize; 2]>>,
    /// Guard segments as given (checked by [`Scene::check_guards`]).
    pub guards: Option<Vec<[usize; 2]>>,
    /// r = v_e / v_g, > 0.
    pub ratio: Option<Rational>,
    /// The intruder's start, inside the closed polygon.
    pub intruder: Option<[Rational; 2]>,
    /// One start per intruder (the scene's `intruders`), inside the closed polygon.
    pub intruders: Option<Vec<[Rational; 2]>>,
}

impl Scene {
    /// Validate the polygon, the ratio and the intruder start.
    pub fn from_raw(raw: &RawScene, limits: &Limits) -> Result<Scene, Error> {
        let polygon = Polygon::new(&raw.polygon, limits).map_err(|e| match e {
            PolygonError::Invalid(i) => Error::Polygon(i),
            PolygonError::Limit(l) => Error::Limit(l),
        })?;
        let ratio = match &raw.ratio {
            None => None,
            Some(r) => {
                let q = r.to_rational();
                if !q.is_positive() {
                    return Err(Error::Scene(SceneError::Ratio(format_rational(&q))));
                }
                Some(q)
            }
        };
        let inside = |p: &[crate::io::number::Num; 2]| {
            let q = [p[0].to_rational(), p[1].to_rational()];
            if polygon.locate(&q) == Containment::Outside {
                return Err(Error::Scene(SceneError::IntruderOutside(format!(
                    "{}, {}",
                    format_rational(&q[0]),
                    format_rational(&q[1])
                ))));
            }
            Ok(q)
        };
        let intruder = raw.intruder.as_ref().map(inside).transpose()?;
        let intruders = match &raw.intruders {
            Some(_) if raw.intruder.is_some() => {
                return Err(Error::Scene(SceneError::Intruders(
                    "give either \"intruder\" (one start for all) or \"intruders\" (one per intruder), not both".into(),
                )))
            }
            Some(ps) => Some(ps.iter().map(inside).collect::<Result<Vec<_>, _>>()?),
            None => None,
        };
        Ok(Scene {
            polygon,
            diagonals: raw.triangulation.clone(),
            guards: raw.guards.clone(),
            ratio,
            intruder,
            intruders,
        })
    }

    /// The intruders' starts for k intruders: the scene's `intruders` (exactly k of them), or
    /// its `intruder` for all, or none (the verdict picks). Another count is an input error.
    pub fn starts(&self, k: usize) -> Result<Vec<[Rational; 2]>, Error> {
        match (&self.intruders, &self.intruder) {
            (Some(v), _) if v.len() == k => Ok(v.clone()),
            (Some(v), _) => Err(Error::Scene(SceneError::Intruders(format!(
                "the scene lists {} starts for {k} intruder{} (give one start per intruder, or \"intruder\" for one start shared by all)",
                v.len(),
                if k == 1 { "" } else { "s" }
            )))),
            (None, Some(p)) => Ok(vec![p.clone()]),
            (None, None) => Ok(Vec::new()),
        }
    }

    /// The scene's triangulation: the given diagonals (validated), else computed.
    pub fn triangulation(&self, how: Triangulator) -> Result<Triangulation, Error> {
        match &self.diagonals {
            Some(d) => triangulate::from_diagonals(&self.polygon, d),
            None => triangulate::triangulate(&self.polygon, how),
        }
    }

    /// Check the given guards against a triangulation: indices in range, distinct endpoints,
    /// each an edge of the triangulation, no segment twice.
    pub fn check_guards(&self, tri: &Triangulation) -> Result<(), Error> {
        let Some(gs) = &self.guards else {
            return Ok(());
        };
        check_guard_list(&self.polygon, tri, gs)
    }
}

/// Check a guard list (see [`Scene::check_guards`]).
pub fn check_guard_list(
    poly: &Polygon,
    tri: &Triangulation,
    gs: &[[usize; 2]],
) -> Result<(), Error> {
    let n = poly.n();
    let mut seen = std::collections::HashMap::new();
    for (i, &[a, b]) in gs.iter().enumerate() {
        let err = |reason: String| {
            Error::Scene(SceneError::Guard {
                index: i,
                from: a,
                to: b,
                reason,
            })
        };
        if a >= n || b >= n {
            return Err(err(format!("names a vertex that does not exist (n = {n})")));
        }
        if a == b {
            return Err(err("joins a vertex to itself".into()));
        }
        if !tri.has_edge(poly, a, b) {
            return Err(err(
                "is not an edge of the triangulation (neither a polygon edge nor a diagonal)"
                    .into(),
            ));
        }
        if let Some(j) = seen.insert((a.min(b), a.max(b)), i) {
            return Err(err(format!("is the same segment as guard {j}")));
        }
    }
    Ok(())
}
