//! The library pipeline, in the order of the paper: load a scene and validate all of it →
//! triangulate (the scene's guards checked against the triangulation once) → deploy →
//! classify → the law at a ratio → the verdict. The command line, the tests, the benches and
//! the fuzz targets all go through here, so a scene is refused the same way everywhere.
//!
//! ```
//! use vigil::pipeline::{Loaded, Source};
//! use vigil::exact::Rational;
//! let loaded = Loaded::load(&Source::Builtin, Default::default(), &Default::default())?;
//! let p = loaded.deploy(None)?; // the scene's guards
//! let law = p.law(&Rational::new(1.into(), 4.into()), Default::default(), Default::default())?;
//! let v = p.verdict(&law)?;
//! assert_eq!(v.tracked(), p.verdict(&law)?.tracked()); // deterministic
//! # Ok::<(), vigil::Error>(())
//! ```

use crate::error::{Error, LimitExceeded, ParseError};
use crate::exact::Rational;
use crate::geodesic::Metric;
use crate::geom::triangulate::Triangulator;
use crate::geom::Triangulation;
use crate::guards::classify::Classification;
use crate::guards::deploy::Deployment;
use crate::io::{self, Format, RawScene};
use crate::law::strategy::{Strategy, Type2};
use crate::limits::Limits;
use crate::scene::Scene;
use crate::verify::multi::MultiVerdict;
use crate::verify::verdict::Verdict;
use std::path::{Path, PathBuf};

/// The built-in example floor plan (`examples/builtin.json`), used when no scene is named.
pub const EXAMPLE_SCENE: &str = include_str!("../examples/builtin.json");

/// Where a scene comes from.
#[derive(Clone, Debug)]
pub enum Source<'a> {
    /// A file; its format from `format`, else from its extension and content.
    File {
        path: &'a Path,
        format: Option<Format>,
    },
    /// The built-in example floor plan.
    Builtin,
    /// Bytes in a known format (fuzz targets, tests).
    Bytes { bytes: &'a [u8], format: Format },
}

impl Source<'_> {
    /// The name errors about the input carry: the file's path, or what else it is.
    pub fn name(&self) -> String {
        match self {
            Source::File { path, .. } => path.display().to_string(),
            Source::Builtin => "the built-in example".into(),
            Source::Bytes { .. } => "the input".into(),
        }
    }
}

/// A scene read and validated whole: the polygon, ratio and intruder start
/// ([`Scene::from_raw`]), the triangulation (the scene's own, checked, else computed) and the
/// scene's guards checked against it ([`Scene::check_guards`]).
#[derive(Clone, Debug)]
pub struct Loaded {
    pub raw: RawScene,
    pub scene: Scene,
    pub tri: Triangulation,
    /// The path of the file it came from, if any.
    pub path: Option<PathBuf>,
}

impl Loaded {
    /// Read and validate all of a scene, as `vigil validate` does. An error about the input's
    /// content names the file it is in.
    pub fn load(
        source: &Source,
        triangulator: Triangulator,
        limits: &Limits,
    ) -> Result<Loaded, Error> {
        let raw = match source {
            Source::File { path, format } => io::read_file(path, *format, limits)?,
            Source::Builtin => io::parse(EXAMPLE_SCENE.as_bytes(), Format::Scene, limits)?,
            Source::Bytes { bytes, format } => io::parse(bytes, *format, limits)?,
        };
        let path = match source {
            Source::File { path, .. } => Some(path.to_path_buf()),
            _ => None,
        };
        let in_file = |e: Error| match (&path, e) {
            (Some(p), Error::Polygon(i)) => Error::InFile {
                file: p.display().to_string(),
                error: Box::new(Error::Polygon(i)),
            },
            (Some(p), Error::Scene(s)) => Error::InFile {
                file: p.display().to_string(),
                error: Box::new(Error::Scene(s)),
            },
            (_, e) => e,
        };
        let scene = Scene::from_raw(&raw, limits).map_err(in_file)?;
        let tri = scene.triangulation(triangulator).map_err(in_file)?;
        scene.check_guards(&tri).map_err(in_file)?;
        Ok(Loaded {
            raw,
            scene,
            tri,
            path,
        })
    }

    /// A scene built in code (tests, generators), triangulated and its guards checked.
    pub fn from_scene(scene: Scene, triangulator: Triangulator) -> Result<Loaded, Error> {
        let tri = scene.triangulation(triangulator)?;
        scene.check_guards(&tri)?;
        Ok(Loaded {
            raw: RawScene::default(),
            scene,
            tri,
            path: None,
        })
    }

    /// Deploy (`guards` checked complete, else the scene's, else the exact minimum) and
    /// classify.
    pub fn deploy(self, guards: Option<&[[usize; 2]]>) -> Result<Pipeline, Error> {
        let deployment = deployment(&self.scene, &self.tri, guards)?;
        let classification =
            crate::guards::classify::classify(&self.scene.polygon, &self.tri, &deployment)?;
        Ok(Pipeline {
            loaded: self,
            deployment,
            classification,
        })
    }
}

/// The deployment a scene works with: `guards`, else the scene's guards (both checked
/// complete), else the exact minimum complete deployment (at most floor(n/4) guards).
pub fn deployment(
    scene: &Scene,
    tri: &Triangulation,
    guards: Option<&[[usize; 2]]>,
) -> Result<Deployment, Error> {
    use crate::guards::deploy;
    match (guards, &scene.guards) {
        (Some(g), _) => deploy::check_given(&scene.polygon, tri, g),
        (None, Some(g)) => deploy::check_given(&scene.polygon, tri, g),
        (None, None) => deploy::minimum(&scene.polygon, tri),
    }
}

/// A deployed and classified scene: every stage after it is a function of this and a ratio.
#[derive(Clone, Debug)]
pub struct Pipeline {
    pub loaded: Loaded,
    pub deployment: Deployment,
    pub classification: Classification,
}

impl Pipeline {
    pub fn scene(&self) -> &Scene {
        &self.loaded.scene
    }

    pub fn tri(&self) -> &Triangulation {
        &self.loaded.tri
    }

    /// The guards' reactive law at `ratio` (SPEC §6).
    pub fn law(&self, ratio: &Rational, metric: Metric, type2: Type2) -> Result<Strategy, Error> {
        Ok(Strategy::new(
            &self.loaded.scene.polygon,
            &self.loaded.tri,
            &self.classification,
            ratio,
            metric,
            type2,
        )?)
    }

    /// The exact verdict of `law` from the scene's intruder start (SPEC §7).
    pub fn verdict(&self, law: &Strategy) -> Result<Verdict, Error> {
        Ok(crate::verify::verdict::certify(
            law,
            &self.loaded.tri,
            self.loaded.scene.intruder.as_ref(),
        )?)
    }

    /// [`Pipeline::verdict`] with every cell's outline kept for drawing.
    pub fn verdict_drawn(&self, law: &Strategy) -> Result<Verdict, Error> {
        Ok(crate::verify::verdict::certify_drawn(
            law,
            &self.loaded.tri,
            self.loaded.scene.intruder.as_ref(),
        )?)
    }

    /// The exact verdict of `law` for k intruders (issue 21, `verify::multi`) from the
    /// scene's starts ([`Scene::starts`]).
    pub fn verdict_k(&self, law: &Strategy, k: usize) -> Result<MultiVerdict, Error> {
        let starts = self.loaded.scene.starts(k)?;
        Ok(crate::verify::multi::certify_k(
            law,
            &self.loaded.tri,
            &starts,
            k,
        )?)
    }

    /// [`Pipeline::verdict_k`] with every cell's outline kept for drawing.
    pub fn verdict_k_drawn(&self, law: &Strategy, k: usize) -> Result<MultiVerdict, Error> {
        let starts = self.loaded.scene.starts(k)?;
        Ok(crate::verify::multi::certify_k_drawn(
            law,
            &self.loaded.tri,
            &starts,
            k,
        )?)
    }

    /// The certified bracket around r_max (SPEC §8); `on_decision` sees each exact verdict.
    pub fn rmax(
        &self,
        opts: &crate::rmax::RmaxOptions,
        on_decision: &mut dyn FnMut(&crate::rmax::Decision),
    ) -> Result<crate::rmax::RmaxReport, Error> {
        Ok(crate::rmax::rmax(
            &self.loaded.scene.polygon,
            &self.loaded.tri,
            &self.classification,
            self.loaded.scene.intruder.as_ref(),
            opts,
            on_decision,
        )?)
    }
}

// The library's typed failures, mapped onto the exit statuses of SPEC §11: a case this
// version does not decide is a refusal (3), a broken invariant an internal error (4).

impl From<crate::law::strategy::StrategyError> for Error {
    fn from(e: crate::law::strategy::StrategyError) -> Error {
        use crate::law::strategy::StrategyError as S;
        match e {
            S::Ratio(_) => Error::Parse(ParseError::new(e.to_string())),
            S::Type2Unsupported { .. } => Error::Unsupported(e.to_string()),
            S::DegenerateGuard { .. } => Error::Internal(e.to_string()),
            S::Field(f) => Error::Internal(f.to_string()),
        }
    }
}

impl From<crate::verify::verdict::VerdictError> for Error {
    fn from(e: crate::verify::verdict::VerdictError) -> Error {
        use crate::verify::partition::PartitionError as P;
        use crate::verify::verdict::VerdictError as V;
        match e {
            V::Partition(
                p @ (P::Unsupported { .. }
                | P::TooThin { .. }
                | P::Incomplete
                | P::NearlyCoincident { .. }),
            ) => Error::Unsupported(p.to_string()),
            V::Partition(p @ P::NoState { .. }) => Error::Internal(p.to_string()),
            V::Internal(m) => Error::Internal(m),
        }
    }
}

impl From<crate::plan::PlanError> for Error {
    fn from(e: crate::plan::PlanError) -> Error {
        use crate::plan::PlanError as P;
        match e {
            P::Strategy(s) => s.into(),
            P::Verdict(v) => v.into(),
            P::Deploy(d) => d,
            P::TooManyGuards { limit, count } => Error::Limit(LimitExceeded {
                what: "the number of guards in the plan".into(),
                value: count.to_string(),
                limit: limit.to_string(),
                flag: "--max-guards",
            }),
            P::NothingBracketed { .. } => Error::Unsupported(e.to_string()),
            P::TooFewGuards { .. } => Error::Parse(ParseError::new(e.to_string())),
            P::Internal(m) => Error::Internal(m),
        }
    }
}

impl From<crate::rmax::RmaxError> for Error {
    fn from(e: crate::rmax::RmaxError) -> Error {
        use crate::rmax::RmaxError as R;
        match e {
            R::Strategy(s) => s.into(),
            R::Verdict(v) => v.into(),
            R::Width(_) => Error::Parse(ParseError::new(e.to_string())),
        }
    }
}

impl From<crate::law::sim::SimError> for Error {
    fn from(e: crate::law::sim::SimError) -> Error {
        use crate::law::sim::SimError as S;
        match e {
            S::Partition(p) => crate::verify::verdict::VerdictError::Partition(p).into(),
            e @ S::NoPlacement { .. } => Error::Internal(e.to_string()),
            other => Error::Parse(ParseError::new(other.to_string())),
        }
    }
}
