// lobe_mesh.wgsl: the 3D lobe view's triangles (the lobe's surface and the arrows of N, L and
// R), each vertex with its own colour, lit flat by a light at the eye so that the surface's
// shape reads from any side.

struct LobeUniforms {
    view_proj: mat4x4<f32>,
    // xyz: the eye, w unused.
    eye: vec4<f32>,
}

struct LobeVertex {
    // xyz: the position in the lobe's frame (normal +z), w unused.
    position: vec4<f32>,
    // rgb: the colour as stored in the target (no sRGB encoding), a unused.
    colour: vec4<f32>,
}

@group(0) @binding(0) var<uniform> u: LobeUniforms;
@group(0) @binding(1) var<storage, read> vertices: array<LobeVertex>;

struct LobeFragment {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) colour: vec3<f32>,
}

@vertex
fn vs_lobe(@builtin(vertex_index) index: u32) -> LobeFragment {
    let v = vertices[index];
    var out: LobeFragment;
    out.clip = u.view_proj * vec4<f32>(v.position.xyz, 1.0);
    out.world = v.position.xyz;
    out.colour = v.colour.rgb;
    return out;
}

@fragment
fn fs_lobe(in: LobeFragment) -> @location(0) vec4<f32> {
    // The face's normal from the screen-space derivatives: flat shading, no normals stored.
    let face = cross(dpdx(in.world), dpdy(in.world));
    let towards_eye = normalize(u.eye.xyz - in.world);
    var lit = 1.0;
    if (dot(face, face) > 0.0) {
        // Either side of a face is lit alike: the view culls nothing.
        lit = 0.35 + 0.65 * abs(dot(normalize(face), towards_eye));
    }
    return vec4<f32>(in.colour * lit, 1.0);
}
