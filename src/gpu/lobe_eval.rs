//! A user's model file evaluated on the GPU: the model's source with `shaders/lobe_eval.wgsl`
//! after it, run over a buffer of (N, L, V) cases. There is no f64 mirror of a user's code, so
//! its plots and its check are these f32 GPU values (the plots say so).

use wgpu::util::DeviceExt as _;

use super::GpuContext;
use super::floor::ModelParams;
use crate::model_file::ModelFile;

/// One input of the model: normal, towards the light, towards the viewer (normalized on the
/// GPU, as the floor does; zero stays zero). Padded to `vec4`s as WGSL lays them out.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct LobeCase {
    /// The normal (w unused).
    pub n: [f32; 4],
    /// Towards the light (w unused).
    pub l: [f32; 4],
    /// Towards the viewer (w unused).
    pub v: [f32; 4],
}

impl LobeCase {
    /// A case from three vectors.
    #[must_use]
    pub fn new(n: [f32; 3], l: [f32; 3], v: [f32; 3]) -> Self {
        Self {
            n: [n[0], n[1], n[2], 0.0],
            l: [l[0], l[1], l[2], 0.0],
            v: [v[0], v[1], v[2], 0.0],
        }
    }
}

/// Cases per dispatch: 16 384 workgroups of 64, well inside every adapter's limit.
const CHUNK: usize = 1 << 20;

/// A model could not be evaluated.
#[derive(Debug, thiserror::Error)]
#[error("evaluating {model} on the GPU failed: {reason}")]
pub struct LobeEvalError {
    /// The model file.
    pub model: String,
    /// Why.
    pub reason: String,
}

/// The compute pipeline of one model file.
pub struct LobeEvaluator {
    pipeline: wgpu::ComputePipeline,
    layout: wgpu::BindGroupLayout,
    origin: String,
    params: usize,
    /// The content hash of the source it was built from.
    pub content_hash: u64,
    /// What the model returns: a BRDF the floor lights by N·L, or a specular factor.
    pub returns: crate::model_file::Returns,
}

impl LobeEvaluator {
    /// Builds the pipeline of `model` (checked already, so its source compiles).
    ///
    /// # Errors
    /// [`LobeEvalError`] if the device refuses the shader or the pipeline anyway.
    pub fn new(gpu: &GpuContext, model: &ModelFile) -> Result<Self, LobeEvalError> {
        let device = &gpu.device;
        let fail = |reason: String| LobeEvalError {
            model: model.origin.clone(),
            reason,
        };
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let module = super::shader_module(
            device,
            &model.origin,
            super::shader_source::lobe_eval(model),
        );
        let buffer = |binding, ty| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: wgpu::BindingType::Buffer {
                ty,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("lobe eval"),
            entries: &[
                buffer(0, wgpu::BufferBindingType::Storage { read_only: true }),
                buffer(1, wgpu::BufferBindingType::Storage { read_only: false }),
                buffer(2, wgpu::BufferBindingType::Uniform),
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("lobe eval"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("lobe eval"),
            layout: Some(&pipeline_layout),
            module: &module,
            entry_point: Some("specular_lab_eval"),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants: &super::compute_constants(),
                zero_initialize_workgroup_memory: true,
            },
            cache: None,
        });
        if let Some(error) = pollster::block_on(scope.pop()) {
            return Err(fail(error.to_string()));
        }
        Ok(Self {
            pipeline,
            layout,
            origin: model.origin.clone(),
            params: model.header.params.len(),
            content_hash: model.content_hash,
            returns: model.header.returns,
        })
    }

    /// The model's value at every case, with its parameters at `params` (in header order).
    ///
    /// # Errors
    /// [`LobeEvalError`] when the parameter count is wrong or the device fails.
    pub fn evaluate(
        &self,
        gpu: &GpuContext,
        cases: &[LobeCase],
        params: &[f32],
    ) -> Result<Vec<f32>, LobeEvalError> {
        if params.len() != self.params {
            return Err(self.fail(format!(
                "{} parameter values for {} parameters",
                params.len(),
                self.params
            )));
        }
        let block = ModelParams::from_f32(params);
        let uniform = gpu
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("lobe params"),
                contents: bytemuck::bytes_of(&block),
                usage: wgpu::BufferUsages::UNIFORM,
            });
        let mut values = Vec::with_capacity(cases.len());
        for chunk in cases.chunks(CHUNK) {
            values.extend(self.evaluate_chunk(gpu, chunk, &uniform)?);
        }
        Ok(values)
    }

    fn fail(&self, reason: String) -> LobeEvalError {
        LobeEvalError {
            model: self.origin.clone(),
            reason,
        }
    }

    fn evaluate_chunk(
        &self,
        gpu: &GpuContext,
        cases: &[LobeCase],
        uniform: &wgpu::Buffer,
    ) -> Result<Vec<f32>, LobeEvalError> {
        if cases.is_empty() {
            return Ok(Vec::new());
        }
        let device = &gpu.device;
        let input = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("lobe cases"),
            contents: bytemuck::cast_slice(cases),
            usage: wgpu::BufferUsages::STORAGE,
        });
        let size = (cases.len() * std::mem::size_of::<f32>()) as u64;
        let output = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("lobe values"),
            size,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("lobe eval"),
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
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: uniform.as_entire_binding(),
                },
            ],
        });
        super::dispatch_and_read(
            gpu,
            "lobe eval",
            &self.pipeline,
            &bind_group,
            cases.len(),
            &output,
            size,
        )
        .map_err(|reason| self.fail(reason))
    }
}

#[cfg(test)]
mod tests {
    use std::mem::{offset_of, size_of};

    use super::LobeCase;

    #[test]
    fn cases_match_the_wgsl_declaration() {
        // The wrapper calls the model's function: a stand-in one makes it a whole module.
        let source = crate::gpu::shader_source::lobe_eval_of(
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
            "specular_lab_Case",
            size_of::<LobeCase>(),
            &[
                ("n", offset_of!(LobeCase, n)),
                ("l", offset_of!(LobeCase, l)),
                ("v", offset_of!(LobeCase, v)),
            ],
        );
    }
}
