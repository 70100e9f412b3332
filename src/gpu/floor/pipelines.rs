//! `FloorPipelines`: the floor shader, its two bind group layouts (plain, textured) and the
//! specialized pipelines, each built once, on first use, for the [`PipelineKey`] a draw needs.

use std::collections::HashMap;

use super::draws::PipelineKey;
use crate::gpu::pipeline::{PipelineSpec, pipeline_layout, render_pipeline, uniform_entry};
use crate::gpu::shading_module;
use crate::shading::SpecForm;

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
    /// Compiles `floor.wgsl` (after `shading.wgsl`); layouts and pipelines come on first use.
    #[must_use]
    pub fn new(device: &wgpu::Device) -> Self {
        let module = shading_module(
            device,
            "floor.wgsl",
            include_str!("../../../shaders/floor.wgsl"),
        );
        Self {
            module,
            textured_layout: None,
            plain_layout: None,
            pipelines: HashMap::new(),
            built: 0,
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

    /// Builds the pipeline for `key` unless it exists.
    pub fn ensure(&mut self, device: &wgpu::Device, key: PipelineKey) {
        if self.pipelines.contains_key(&key) {
            return;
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
            (None, true) => ("vs_floor", "fs_textured"),
            (None, false) => ("vs_floor", "fs_plain"),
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

    /// How many pipelines were built in all.
    #[must_use]
    pub fn built(&self) -> usize {
        self.built
    }
}
