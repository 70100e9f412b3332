//! `FloorPipelines`: the floor shader, its two bind group layouts (plain, textured) and the
//! specialized pipelines, each built once, on first use, for the [`PipelineKey`] a draw needs.
//!
//! A draw shaded by a model file ([`PipelineKey::model`]) uses `shaders/floor_model.wgsl` after
//! the model's source instead (one module per content hash, compiled on first use), with its
//! parameters in a uniform block of group 1 ([`ModelParams`]): a new parameter value is a buffer
//! write, never a new pipeline.

use std::collections::HashMap;

use super::draws::PipelineKey;
use crate::gpu::pipeline::{PipelineSpec, pipeline_layout, render_pipeline, uniform_entry};
use crate::gpu::{shader_module, shader_source};
use crate::model_file::{MAX_PARAMS, ModelFile};
use crate::shading::SpecForm;

/// A model file's parameter values as `shared/model_params.wgsl`'s `specular_lab_Params` holds them:
/// [`MAX_PARAMS`] f32s in `vec4`s, in header order, unused ones zero (no padding: every `vec4`
/// fills its 16-byte array stride).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ModelParams {
    /// The values, four to a `vec4`.
    pub values: [[f32; 4]; MAX_PARAMS / 4],
}

impl ModelParams {
    /// The block holding `values` (at most [`MAX_PARAMS`]; more are left out).
    #[must_use]
    pub fn new(values: &[f64]) -> Self {
        let narrowed: Vec<f32> = values.iter().map(|v| *v as f32).collect();
        Self::from_f32(&narrowed)
    }

    /// The block holding `values` as they are (at most [`MAX_PARAMS`]; more are left out).
    #[must_use]
    pub fn from_f32(values: &[f32]) -> Self {
        let mut block = Self::default();
        for (i, value) in values.iter().take(MAX_PARAMS).enumerate() {
            block.values[i / 4][i % 4] = *value;
        }
        block
    }
}

/// A model file's shader could not be built (the device refused it, though naga had checked it).
#[derive(Debug, thiserror::Error)]
#[error("{origin}: the floor shader of this model could not be built: {reason}")]
pub struct ModelPipelineError {
    /// The model file.
    pub origin: String,
    /// The device's message.
    pub reason: String,
}

/// A bind group layout with its pipeline layout.
struct Layout {
    bind_group: wgpu::BindGroupLayout,
    pipeline: wgpu::PipelineLayout,
}

/// The floor's shader module, layouts and pipeline cache.
pub struct FloorPipelines {
    module: wgpu::ShaderModule,
    textured_layout: Option<Layout>,
    plain_layout: Option<Layout>,
    pipelines: HashMap<PipelineKey, wgpu::RenderPipeline>,
    built: usize,
    // Model files' floor shaders by content hash, and their pipeline layouts (plain, textured)
    // with the parameters' group.
    model_modules: HashMap<u64, wgpu::ShaderModule>,
    params_layout: Option<wgpu::BindGroupLayout>,
    model_layouts: [Option<wgpu::PipelineLayout>; 2],
}

fn make_layout(device: &wgpu::Device, textured: bool) -> Layout {
    let mut entries = vec![uniform_entry(0, wgpu::ShaderStages::VERTEX_FRAGMENT)];
    if textured {
        entries.push(wgpu::BindGroupLayoutEntry {
            binding: 1,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Float { filterable: true },
                view_dimension: wgpu::TextureViewDimension::D2,
                multisampled: false,
            },
            count: None,
        });
        entries.push(wgpu::BindGroupLayoutEntry {
            binding: 2,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
            count: None,
        });
    }
    let label = if textured {
        "floor textured"
    } else {
        "floor plain"
    };
    let bind_group = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &entries,
    });
    let pipeline = pipeline_layout(device, label, Some(&bind_group));
    Layout {
        bind_group,
        pipeline,
    }
}

impl FloorPipelines {
    /// Compiles `floor.wgsl` ([`shader_source::floor`]); layouts and pipelines come on first use.
    #[must_use]
    pub fn new(device: &wgpu::Device) -> Self {
        let module = shader_module(device, "floor.wgsl", shader_source::floor());
        Self {
            module,
            textured_layout: None,
            plain_layout: None,
            pipelines: HashMap::new(),
            built: 0,
            model_modules: HashMap::new(),
            params_layout: None,
            model_layouts: [None, None],
        }
    }

    /// The bind group layout and pipeline layout of a textured or a plain draw.
    pub fn layout(
        &mut self,
        device: &wgpu::Device,
        textured: bool,
    ) -> (wgpu::BindGroupLayout, wgpu::PipelineLayout) {
        let slot = if textured {
            &mut self.textured_layout
        } else {
            &mut self.plain_layout
        };
        let layout = slot.get_or_insert_with(|| make_layout(device, textured));
        // wgpu handles are reference-counted: cloning is cheap.
        (layout.bind_group.clone(), layout.pipeline.clone())
    }

    /// The bind group layout of a model file's parameters (group 1).
    pub fn params_layout(&mut self, device: &wgpu::Device) -> wgpu::BindGroupLayout {
        self.params_layout
            .get_or_insert_with(|| {
                device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some("floor model params"),
                    entries: &[uniform_entry(0, wgpu::ShaderStages::FRAGMENT)],
                })
            })
            .clone()
    }

    /// Builds the pipeline for `key` unless it exists; `model` is the model file of a key with
    /// [`PipelineKey::model`] set (its content hash), else ignored.
    ///
    /// # Errors
    /// [`ModelPipelineError`] when the device refuses a model file's shader or pipeline.
    pub fn ensure(
        &mut self,
        device: &wgpu::Device,
        key: PipelineKey,
        model: Option<&ModelFile>,
    ) -> Result<(), ModelPipelineError> {
        if self.pipelines.contains_key(&key) {
            return Ok(());
        }
        if let (Some(_), Some(model)) = (key.model, model) {
            return self.ensure_model(device, key, model);
        }
        let (_, layout) = self.layout(device, key.textured);
        let variant = key.variant;
        let form = match variant.form {
            SpecForm::Stable => 0.0,
            SpecForm::NaivePow => 1.0,
            SpecForm::Schlick => 2.0,
        };
        let mut constants = vec![
            ("SHADE", key.shade.constant()),
            ("SRGB_OUTPUT", f64::from(u8::from(key.srgb))),
            ("NORMALIZED", f64::from(u8::from(key.normalized))),
            ("SPEC_FORM", form),
            ("SPECULAR_ONLY", f64::from(u8::from(variant.specular_only))),
        ];
        if let Some(quads) = variant.gouraud_quads {
            constants.push(("GOURAUD_QUADS", f64::from(quads)));
        }
        let (vertex_entry, fragment_entry) = match (variant.gouraud_quads, key.textured) {
            (None, true) => ("specular_lab_vs_floor", "fs_textured"),
            (None, false) => ("specular_lab_vs_floor", "fs_plain"),
            (Some(_), true) => ("vs_gouraud", "fs_gouraud_textured"),
            (Some(_), false) => ("vs_gouraud", "fs_gouraud_plain"),
        };
        let pipeline = render_pipeline(
            device,
            &PipelineSpec {
                label: "floor",
                layout: &layout,
                module: &self.module,
                vertex_entry,
                fragment_entry,
                constants: &constants,
                depth_compare: variant.depth_buffer.then_some(wgpu::CompareFunction::Less),
                samples: variant.msaa,
            },
        );
        self.pipelines.insert(key, pipeline);
        self.built += 1;
        Ok(())
    }

    fn ensure_model(
        &mut self,
        device: &wgpu::Device,
        key: PipelineKey,
        model: &ModelFile,
    ) -> Result<(), ModelPipelineError> {
        let layout = self.model_layout(device, key.textured);
        // The model was checked on its own by naga; the device could still refuse the whole
        // shader (a limit, a driver): catch that here instead of as an uncaptured fault.
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let module = self.model_module(device, model);
        let fragment_entry = if key.textured {
            "specular_lab_fs_textured"
        } else {
            "specular_lab_fs_plain"
        };
        let pipeline = render_pipeline(
            device,
            &PipelineSpec {
                label: "floor model",
                layout: &layout,
                module: &module,
                vertex_entry: "specular_lab_vs_floor",
                fragment_entry,
                constants: &[("specular_lab_SRGB_OUTPUT", f64::from(u8::from(key.srgb)))],
                depth_compare: key
                    .variant
                    .depth_buffer
                    .then_some(wgpu::CompareFunction::Less),
                samples: key.variant.msaa,
            },
        );
        if let Some(error) = pollster::block_on(scope.pop()) {
            // A module the device refused is not kept: a fixed file has another hash anyway.
            self.model_modules.remove(&model.content_hash);
            return Err(ModelPipelineError {
                origin: model.origin.clone(),
                reason: error.to_string(),
            });
        }
        self.pipelines.insert(key, pipeline);
        self.built += 1;
        Ok(())
    }

    /// The compiled `floor.wgsl` ([`shader_source::floor`]).
    pub(super) fn module(&self) -> &wgpu::ShaderModule {
        &self.module
    }

    /// The floor shader of `model` ([`shader_source::floor_model`]), compiled on first
    /// use, one per content hash. Call it inside an error scope: the device may refuse it.
    pub(super) fn model_module(
        &mut self,
        device: &wgpu::Device,
        model: &ModelFile,
    ) -> wgpu::ShaderModule {
        self.model_modules
            .entry(model.content_hash)
            .or_insert_with(|| {
                shader_module(device, &model.origin, shader_source::floor_model(model))
            })
            .clone()
    }

    /// Forgets a model's floor shader the device refused (a fixed file has another hash).
    pub(super) fn drop_model_module(&mut self, content_hash: u64) {
        self.model_modules.remove(&content_hash);
    }

    /// The pipeline layouts of a model file's draws: group 0 plain or textured, group 1 its
    /// parameters.
    pub(super) fn model_layout(
        &mut self,
        device: &wgpu::Device,
        textured: bool,
    ) -> wgpu::PipelineLayout {
        let (group0, _) = self.layout(device, textured);
        let params = self.params_layout(device);
        self.model_layouts[usize::from(textured)]
            .get_or_insert_with(|| {
                device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                    label: Some("floor model"),
                    bind_group_layouts: &[Some(&group0), Some(&params)],
                    immediate_size: 0,
                })
            })
            .clone()
    }

    /// Forgets every model file's shader and pipelines but those of `content_hashes`: what a
    /// hot-reloaded file's earlier versions left behind.
    pub(super) fn retain_models(&mut self, content_hashes: &[u64]) {
        self.model_modules
            .retain(|hash, _| content_hashes.contains(hash));
        self.pipelines
            .retain(|key, _| key.model.is_none_or(|hash| content_hashes.contains(&hash)));
    }

    /// The pipeline for `key`, if built.
    #[must_use]
    pub fn get(&self, key: &PipelineKey) -> Option<&wgpu::RenderPipeline> {
        self.pipelines.get(key)
    }

    /// The keys of the pipelines built, sorted.
    #[must_use]
    pub fn keys(&self) -> Vec<PipelineKey> {
        let mut keys: Vec<PipelineKey> = self.pipelines.keys().copied().collect();
        keys.sort();
        keys
    }

    /// How many model files' floor shaders were compiled (one per content hash).
    #[must_use]
    pub fn model_modules(&self) -> usize {
        self.model_modules.len()
    }

    /// How many pipelines were built in all (forgotten ones included).
    #[must_use]
    pub fn built(&self) -> usize {
        self.built
    }
}
