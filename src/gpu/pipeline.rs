//! The one description of a render pipeline that the floor, the light marker and the fill pass
//! share: what differs between them is named in [`PipelineSpec`], the rest is the same for all.

use super::{COLOR_FORMAT, DEPTH_FORMAT};

/// What differs between the tool's render pipelines. Every pipeline draws without vertex
/// buffers (positions come from the vertex index), culls nothing (the chapter's floor triangles
/// wind clockwise seen from above), writes colour in [`COLOR_FORMAT`] and, only into a target
/// with a depth buffer, depth in [`DEPTH_FORMAT`].
pub struct PipelineSpec<'a> {
    /// Debug label.
    pub label: &'a str,
    /// The pipeline layout.
    pub layout: &'a wgpu::PipelineLayout,
    /// The module holding both entry points.
    pub module: &'a wgpu::ShaderModule,
    /// Vertex entry point.
    pub vertex_entry: &'a str,
    /// Fragment entry point.
    pub fragment_entry: &'a str,
    /// Pipeline-overridable constants (specialization), by name.
    pub constants: &'a [(&'a str, f64)],
    /// Depth test, for targets with a depth buffer; None: the target has none.
    pub depth_compare: Option<wgpu::CompareFunction>,
    /// MSAA samples per pixel (the target must have as many).
    pub samples: u32,
}

/// Builds the render pipeline `spec` describes.
#[must_use]
pub fn render_pipeline(device: &wgpu::Device, spec: &PipelineSpec<'_>) -> wgpu::RenderPipeline {
    let options = wgpu::PipelineCompilationOptions {
        constants: spec.constants,
        // Render pipelines have no workgroup memory.
        zero_initialize_workgroup_memory: false,
    };
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(spec.label),
        layout: Some(spec.layout),
        vertex: wgpu::VertexState {
            module: spec.module,
            entry_point: Some(spec.vertex_entry),
            compilation_options: options.clone(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState {
            cull_mode: None,
            ..wgpu::PrimitiveState::default()
        },
        depth_stencil: spec.depth_compare.map(|compare| wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(true),
            depth_compare: Some(compare),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        }),
        multisample: wgpu::MultisampleState {
            count: spec.samples.max(1),
            ..wgpu::MultisampleState::default()
        },
        fragment: Some(wgpu::FragmentState {
            module: spec.module,
            entry_point: Some(spec.fragment_entry),
            compilation_options: options,
            targets: &[Some(COLOR_FORMAT.into())],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// A uniform buffer at `binding`, seen by the stages in `visibility`.
#[must_use]
pub fn uniform_entry(binding: u32, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

/// A pipeline layout of one bind group (or none).
#[must_use]
pub fn pipeline_layout(
    device: &wgpu::Device,
    label: &str,
    bind_group: Option<&wgpu::BindGroupLayout>,
) -> wgpu::PipelineLayout {
    let groups: Vec<Option<&wgpu::BindGroupLayout>> = bind_group.into_iter().map(Some).collect();
    device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &groups,
        immediate_size: 0,
    })
}
