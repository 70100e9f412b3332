//! `StabilityPass`: the stability probe's compute pass. It runs `shading.wgsl`'s `light_terms`
//! and `naive_light_terms` on the GPU for a buffer of [`StabilityCase`]s and reads back one
//! [`StabilityOutput`] per case. The experiment that builds the cases and judges the outputs
//! (`experiments::stability`) sits above the GPU layer and uses this pass.

use glam::Vec3;
use wgpu::util::DeviceExt as _;

use super::{GpuContext, shader_module, shader_source};
use crate::shading::Model;

/// One probe input, laid out as the GPU reads it (std430-compatible, 16-byte aligned vec4s):
///
/// ```wgsl
/// struct StabilityCase {
///     normal: vec4<f32>,    // xyz used, w = 0
///     to_light: vec4<f32>,  // xyz used, w = 0
///     to_view: vec4<f32>,   // xyz used, w = 0
///     shininess: f32,
///     model: u32,           // Model::gpu_id: 0 Phong, 1 Blinn-Phong
///     normalized: u32,      // 0 or 1
///     _pad: u32,
/// }
/// ```
/// 64 bytes, so an array of them has no padding between elements.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct StabilityCase {
    /// Surface normal (xyz; need not be unit), w = 0.
    pub normal: [f32; 4],
    /// Light position − point (xyz; need not be unit), w = 0.
    pub to_light: [f32; 4],
    /// Eye − point (xyz; need not be unit), w = 0.
    pub to_view: [f32; 4],
    /// Shininess n, in [0, 1e7].
    pub shininess: f32,
    /// [`Model::gpu_id`]; the WGSL treats every value but 0 as Blinn-Phong.
    pub model: u32,
    /// 1 to multiply the lobe by its normalization factor, 0 not to.
    pub normalized: u32,
    /// Padding to 64 bytes; 0.
    // The name is the one the probe and the WGSL struct use; it is public so that the probe can
    // build cases with a struct literal.
    #[allow(clippy::pub_underscore_fields)]
    pub _pad: u32,
}

impl StabilityCase {
    /// A case from its vectors and shading parameters.
    #[must_use]
    pub fn new(
        normal: Vec3,
        to_light: Vec3,
        to_view: Vec3,
        model: Model,
        shininess: f32,
        normalized: bool,
    ) -> Self {
        Self {
            normal: normal.extend(0.0).to_array(),
            to_light: to_light.extend(0.0).to_array(),
            to_view: to_view.extend(0.0).to_array(),
            shininess,
            model: model.gpu_id(),
            normalized: u32::from(normalized),
            _pad: 0,
        }
    }

    /// The model as the WGSL reads `model`: 0 is Phong, anything else Blinn-Phong.
    #[must_use]
    pub fn shading_model(&self) -> Model {
        if self.model == Model::Phong.gpu_id() {
            Model::Phong
        } else {
            Model::BlinnPhong
        }
    }

    /// Whether the case asks for the normalized lobe (`normalized != 0`, as the WGSL reads it).
    #[must_use]
    pub fn is_normalized(&self) -> bool {
        self.normalized != 0
    }

    /// The normal, light and view vectors.
    #[must_use]
    pub fn vectors(&self) -> (Vec3, Vec3, Vec3) {
        (
            Vec3::from_slice(&self.normal[..3]),
            Vec3::from_slice(&self.to_light[..3]),
            Vec3::from_slice(&self.to_view[..3]),
        )
    }
}

/// One probe output as the GPU writes it: stable (diffuse, specular) and naive (diffuse,
/// specular). WGSL: `struct StabilityOutput { stable: vec2<f32>, naive: vec2<f32> }`, 16 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct StabilityOutput {
    /// `light_terms`: (diffuse, specular).
    pub stable: [f32; 2],
    /// `naive_light_terms`: (diffuse, specular).
    pub naive: [f32; 2],
}

/// Cases per dispatch: small enough for every adapter's storage-buffer and dispatch limits.
const CHUNK: usize = 1 << 16;

/// A probe failed on the GPU.
#[derive(Debug, thiserror::Error)]
#[error("the GPU probe failed: {0}")]
pub struct StabilityPassError(String);

/// The probe pipeline on one device.
pub struct StabilityPass {
    pipeline: wgpu::ComputePipeline,
    layout: wgpu::BindGroupLayout,
}

impl StabilityPass {
    /// Builds the probe pipeline: `shading.wgsl` and `stability.wgsl` ([`shader_source::stability`]).
    #[must_use]
    pub fn new(gpu: &GpuContext) -> Self {
        let device = &gpu.device;
        let module = shader_module(device, "stability.wgsl", shader_source::stability());
        let storage = |binding, read_only| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Storage { read_only },
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("probe"),
            entries: &[storage(0, true), storage(1, false)],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("probe"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("probe"),
            layout: Some(&pipeline_layout),
            module: &module,
            entry_point: Some("probe"),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants: &super::compute_constants(),
                zero_initialize_workgroup_memory: true,
            },
            cache: None,
        });
        Self { pipeline, layout }
    }

    /// Evaluates every case on the GPU, in order.
    ///
    /// # Errors
    /// [`StabilityPassError`] when a readback fails.
    pub fn run(
        &self,
        gpu: &GpuContext,
        cases: &[StabilityCase],
    ) -> Result<Vec<StabilityOutput>, StabilityPassError> {
        let mut outputs = Vec::with_capacity(cases.len());
        for chunk in cases.chunks(CHUNK) {
            outputs.extend(self.run_chunk(gpu, chunk)?);
        }
        Ok(outputs)
    }

    fn run_chunk(
        &self,
        gpu: &GpuContext,
        cases: &[StabilityCase],
    ) -> Result<Vec<StabilityOutput>, StabilityPassError> {
        let device = &gpu.device;
        let input = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("probe cases"),
            contents: bytemuck::cast_slice(cases),
            usage: wgpu::BufferUsages::STORAGE,
        });
        let size = std::mem::size_of_val(cases) as u64
            / std::mem::size_of::<StabilityCase>() as u64
            * std::mem::size_of::<StabilityOutput>() as u64;
        let output = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("probe outputs"),
            size,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("probe"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: input.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: output.as_entire_binding(),
                },
            ],
        });
        super::dispatch_and_read(
            gpu,
            "probe",
            &self.pipeline,
            &bind_group,
            cases.len(),
            &output,
            size,
        )
        .map_err(StabilityPassError)
    }
}

#[cfg(test)]
mod tests {
    use std::mem::{offset_of, size_of};

    use super::{StabilityCase, StabilityOutput};

    fn source() -> String {
        crate::gpu::shader_source::stability()
    }

    #[test]
    fn cases_match_the_wgsl_declaration() {
        crate::gpu::wgsl_layout::assert_matches_wgsl(
            &source(),
            "StabilityCase",
            size_of::<StabilityCase>(),
            &[
                ("normal", offset_of!(StabilityCase, normal)),
                ("to_light", offset_of!(StabilityCase, to_light)),
                ("to_view", offset_of!(StabilityCase, to_view)),
                ("shininess", offset_of!(StabilityCase, shininess)),
                ("model", offset_of!(StabilityCase, model)),
                ("normalized", offset_of!(StabilityCase, normalized)),
                ("_pad", offset_of!(StabilityCase, _pad)),
            ],
        );
    }

    #[test]
    fn outputs_match_the_wgsl_declaration() {
        crate::gpu::wgsl_layout::assert_matches_wgsl(
            &source(),
            "StabilityOutput",
            size_of::<StabilityOutput>(),
            &[
                ("stable", offset_of!(StabilityOutput, stable)),
                ("naive", offset_of!(StabilityOutput, naive)),
            ],
        );
    }
}
