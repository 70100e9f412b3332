//! The lobe the BRDF views (the θh/θd image slice, the albedo against incidence) analyse:
//! f(L, V) about the normal N = +Z, from a built-in model's f64 mirror or a model file on the
//! GPU, evaluated a batch of (L, V) pairs at a time (one dispatch per batch for a file).

use glam::DVec3;
use rayon::prelude::*;

use super::model_curves::ModelLobe;
use crate::gpu::GpuContext;
use crate::gpu::lobe_eval::LobeEvalError;
use crate::shading::{self, Model};

/// A lobe to analyse.
#[derive(Clone, Copy)]
pub enum BrdfLobe<'a> {
    /// A built-in model, from the f64 mirror (`shading::light_terms`'s specular term).
    Builtin {
        /// Phong or Blinn-Phong.
        model: Model,
        /// The exponent n.
        shininess: f64,
        /// Whether the lobe is scaled by `shading::normalization_factor` (a BRDF), or the
        /// chapter's bare specular factor.
        normalized: bool,
    },
    /// A model file, GPU f32.
    File {
        /// The GPU it runs on.
        gpu: &'a GpuContext,
        /// Its compiled evaluator and parameter values.
        lobe: ModelLobe<'a>,
        /// Its name and values, `GGX (Trowbridge-Reitz) roughness=0.25`.
        name: &'a str,
        /// Whether its header says it is normalized (a BRDF).
        normalized: bool,
    },
}

impl BrdfLobe<'_> {
    /// The lobe's value at each (L, V) pair (unit vectors about N = +Z), in order.
    ///
    /// # Errors
    /// [`LobeEvalError`] when a model file's evaluation fails on the device.
    pub fn values(&self, pairs: &[[DVec3; 2]]) -> Result<Vec<f64>, LobeEvalError> {
        match *self {
            Self::Builtin {
                model,
                shininess,
                normalized,
            } => Ok(pairs
                .par_iter()
                .map(|[l, v]| {
                    shading::light_terms(DVec3::Z, *l, *v, model, shininess, normalized).specular
                })
                .collect()),
            Self::File { gpu, lobe, .. } => lobe.pair_values(gpu, pairs),
        }
    }

    /// Whether the lobe is a BRDF (normalized) rather than a specular factor.
    #[must_use]
    pub fn is_brdf(&self) -> bool {
        match *self {
            Self::Builtin { normalized, .. } | Self::File { normalized, .. } => normalized,
        }
    }

    /// What its values are, as a colour bar or a readout names them: `f (1/sr)` for a BRDF,
    /// `specular factor` for a bare factor.
    #[must_use]
    pub fn value_name(&self) -> &'static str {
        if self.is_brdf() {
            "f (1/sr)"
        } else {
            "specular factor"
        }
    }

    /// The lobe's name as the views title it: `Phong 8`, `Blinn-Phong 32 normalized`, a model
    /// file's name and values.
    #[must_use]
    pub fn name(&self) -> String {
        match *self {
            Self::Builtin {
                model,
                shininess,
                normalized,
            } => format!(
                "{} {shininess}{}",
                model.name(),
                if normalized { " normalized" } else { "" }
            ),
            Self::File { name, .. } => name.to_owned(),
        }
    }

    /// Where its values come from: `f64 mirror` or `GPU f32`.
    #[must_use]
    pub fn source(&self) -> &'static str {
        match self {
            Self::Builtin { .. } => "f64 mirror",
            Self::File { .. } => "GPU f32",
        }
    }
}
