//! The floor's uniform block, laid out as `shaders/shared/floor_stage.wgsl`'s
//! `specular_lab_FloorUniforms`, the one declaration both floors use (a test holds the size and
//! every offset against naga's layout of it).

use crate::scene::{ColorMode, Scene};
use crate::shading::Model;

/// The floor's uniforms, as `shared/floor_stage.wgsl` declares them: 16-byte aligned vectors first, then
/// scalars, 160 bytes in all.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub struct FloorUniforms {
    /// The camera's view-projection matrix, column-major.
    pub view_proj: [[f32; 4]; 4],
    /// Camera position, w = 1.
    pub eye: [f32; 4],
    /// Light position, w = 1.
    pub light: [f32; 4],
    /// x: half edge, y: height, z: texture repeat, w: padding.
    pub floor: [f32; 4],
    /// Ambient factor.
    pub ambient: f32,
    /// Specular strength.
    pub specular_strength: f32,
    /// Phong's exponent.
    pub phong_shininess: f32,
    /// Blinn-Phong's exponent.
    pub blinn_phong_shininess: f32,
    /// [`Model::gpu_id`] of the model a run-time pipeline shades.
    pub model: u32,
    /// 1 when the output is sRGB-encoded.
    pub srgb: u32,
    /// 1 when the lobes are energy-normalized.
    pub normalized: u32,
    /// The specular difference that maps to full colour in the heat map.
    pub difference_scale: f32,
    /// What a model file's specular value is multiplied by (its `specular_scale`); 1 for the
    /// built-in models, which do not read it.
    pub model_scale: f32,
    /// Pads the block to a multiple of 16 bytes, as WGSL lays it out.
    pub padding: [f32; 3],
}

impl FloorUniforms {
    /// The uniforms of one draw of `scene` through a viewport of `aspect`, shaded by `model`.
    #[must_use]
    pub fn new(scene: &Scene, aspect: f64, model: Model) -> Self {
        let f = &scene.floor;
        let m = &scene.material;
        Self {
            view_proj: scene.camera.view_projection(aspect).to_cols_array_2d(),
            eye: scene.camera.position.extend(1.0).to_array(),
            light: scene.light.position.extend(1.0).to_array(),
            floor: [0.5 * f.size, f.height, f.texture_repeat, 0.0],
            ambient: m.ambient,
            specular_strength: m.specular_strength,
            phong_shininess: m.phong_shininess,
            blinn_phong_shininess: m.blinn_phong_shininess,
            model: model.gpu_id(),
            srgb: u32::from(scene.color_mode == ColorMode::Srgb),
            normalized: u32::from(m.normalized),
            difference_scale: scene.view.difference_scale,
            model_scale: 1.0,
            padding: [0.0; 3],
        }
    }

    /// These uniforms for a model file drawn at `specular_scale` (see [`Self::model_scale`]).
    #[must_use]
    pub fn with_model_scale(self, specular_scale: f32) -> Self {
        Self {
            model_scale: specular_scale,
            ..self
        }
    }
}

#[cfg(test)]
mod tests {
    use std::mem::{offset_of, size_of};

    use super::FloorUniforms;
    use crate::gpu::floor::ModelParams;

    fn fields() -> [(&'static str, usize); 13] {
        [
            ("view_proj", offset_of!(FloorUniforms, view_proj)),
            ("eye", offset_of!(FloorUniforms, eye)),
            ("light", offset_of!(FloorUniforms, light)),
            ("floor", offset_of!(FloorUniforms, floor)),
            ("ambient", offset_of!(FloorUniforms, ambient)),
            (
                "specular_strength",
                offset_of!(FloorUniforms, specular_strength),
            ),
            (
                "phong_shininess",
                offset_of!(FloorUniforms, phong_shininess),
            ),
            (
                "blinn_phong_shininess",
                offset_of!(FloorUniforms, blinn_phong_shininess),
            ),
            ("model", offset_of!(FloorUniforms, model)),
            ("srgb", offset_of!(FloorUniforms, srgb)),
            ("normalized", offset_of!(FloorUniforms, normalized)),
            (
                "difference_scale",
                offset_of!(FloorUniforms, difference_scale),
            ),
            ("model_scale", offset_of!(FloorUniforms, model_scale)),
        ]
    }

    #[test]
    fn matches_the_wgsl_declaration() {
        // The one declaration both floors use (shared/floor_stage.wgsl), in a composed module.
        crate::gpu::wgsl_layout::assert_matches_wgsl(
            &crate::gpu::shader_source::floor(),
            "specular_lab_FloorUniforms",
            size_of::<FloorUniforms>(),
            &fields(),
        );
    }

    #[test]
    fn model_params_match_the_wgsl_declaration() {
        // The wrapper calls the model's function: a stand-in one makes it a whole module.
        let source = crate::gpu::shader_source::floor_model_of(
            "fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>) -> f32 \
             { return 0.0; }",
            crate::gpu::shader_source::ModelShape {
                params: 0,
                frame: false,
                rgb: false,
                returns: crate::model_file::Returns::Factor,
            },
        );
        crate::gpu::wgsl_layout::assert_matches_wgsl(
            &source,
            "specular_lab_Params",
            size_of::<ModelParams>(),
            &[("values", offset_of!(ModelParams, values))],
        );
    }
}
