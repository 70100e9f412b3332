//! The WGSL source of every shader module, composed from `shaders/`: each shader file after the
//! shared files it uses (`shaders/shared/`, every name in them `specular_lab_`-prefixed, so they
//! can sit beside a user's model file), so that every WGSL function is defined once. The heat
//! map's colours are generated here from [`crate::scene::model_colors`].

use std::fmt::Write as _;

use crate::model_file::brdf_glsl::LUMINANCE;
use crate::model_file::{ModelFile, Returns};
use crate::scene::model_colors::{BLINN_PHONG_RGB, PHONG_RGB};

/// `shaders/shading.wgsl`: the shading math.
pub const SHADING: &str = include_str!("../../shaders/shading.wgsl");
/// `shaders/shared/vectors.wgsl`: `specular_lab_unit_or_zero`.
pub const VECTORS: &str = include_str!("../../shaders/shared/vectors.wgsl");
/// `shaders/shared/srgb.wgsl`: `specular_lab_linear_to_srgb`.
pub const SRGB: &str = include_str!("../../shaders/shared/srgb.wgsl");
/// `shaders/shared/floor_stage.wgsl`: the floor's uniform block, bindings and vertex stage.
pub const FLOOR_STAGE: &str = include_str!("../../shaders/shared/floor_stage.wgsl");
/// `shaders/shared/heat_map.wgsl`: `specular_lab_difference_color` (after [`heat_map_colors`]).
pub const HEAT_MAP: &str = include_str!("../../shaders/shared/heat_map.wgsl");
/// `shaders/shared/model_params.wgsl`: a model file's parameter block and `specular_lab_param`.
pub const MODEL_PARAMS: &str = include_str!("../../shaders/shared/model_params.wgsl");
/// `shaders/shared/compute.wgsl`: the compute workgroup size, an override.
pub const COMPUTE: &str = include_str!("../../shaders/shared/compute.wgsl");

/// `shaders/floor.wgsl`: the built-in models' floor.
pub const FLOOR: &str = include_str!("../../shaders/floor.wgsl");
/// `shaders/floor_model.wgsl`: a model file's floor.
pub const FLOOR_MODEL: &str = include_str!("../../shaders/floor_model.wgsl");
/// `shaders/difference_compose.wgsl`: two sides' images into the heat map.
pub const DIFFERENCE_COMPOSE: &str = include_str!("../../shaders/difference_compose.wgsl");
/// `shaders/lobe_eval.wgsl`: a model file over a buffer of cases.
pub const LOBE_EVAL: &str = include_str!("../../shaders/lobe_eval.wgsl");
/// `shaders/stability.wgsl`: the stability probe.
pub const STABILITY: &str = include_str!("../../shaders/stability.wgsl");

/// Every shader file, by its path under `shaders/`: for the tests that read them all.
pub const FILES: [(&str, &str); 12] = [
    ("shading.wgsl", SHADING),
    ("shared/vectors.wgsl", VECTORS),
    ("shared/srgb.wgsl", SRGB),
    ("shared/floor_stage.wgsl", FLOOR_STAGE),
    ("shared/heat_map.wgsl", HEAT_MAP),
    ("shared/model_params.wgsl", MODEL_PARAMS),
    ("shared/compute.wgsl", COMPUTE),
    ("floor.wgsl", FLOOR),
    ("floor_model.wgsl", FLOOR_MODEL),
    ("difference_compose.wgsl", DIFFERENCE_COMPOSE),
    ("lobe_eval.wgsl", LOBE_EVAL),
    ("stability.wgsl", STABILITY),
];

/// The name of the override that sets every compute shader's workgroup size.
pub const COMPUTE_WORKGROUP_OVERRIDE: &str = "specular_lab_COMPUTE_WORKGROUP";

/// The heat map's two colours as WGSL constants, from the models' colours.
#[must_use]
pub fn heat_map_colors() -> String {
    let constant = |name: &str, [r, g, b]: [u8; 3]| {
        format!("const specular_lab_{name} = vec3<f32>({r}.0, {g}.0, {b}.0);\n")
    };
    format!(
        "// Generated from src/scene/model_colors.rs (sRGB bytes).\n{}{}",
        constant("PHONG_RGB", PHONG_RGB),
        constant("BLINN_PHONG_RGB", BLINN_PHONG_RGB)
    )
}

fn compose(parts: &[&str]) -> String {
    parts.join("\n")
}

/// The built-in floor: the shared files it uses, `shading.wgsl`, then `floor.wgsl`.
#[must_use]
pub fn floor() -> String {
    compose(&[
        VECTORS,
        SRGB,
        FLOOR_STAGE,
        &heat_map_colors(),
        HEAT_MAP,
        SHADING,
        FLOOR,
    ])
}

/// The stability probe: the unit vectors, `shading.wgsl`, then `stability.wgsl`.
#[must_use]
pub fn stability() -> String {
    compose(&[VECTORS, COMPUTE, SHADING, STABILITY])
}

/// The difference view's compose pass.
#[must_use]
pub fn difference_compose() -> String {
    compose(&[&heat_map_colors(), HEAT_MAP, DIFFERENCE_COMPOSE])
}

/// `wrapper` with its `/*PARAMS*/` made the model's parameters, in header order, and its
/// `/*FRAME*/` the tangent frame where the model's function takes one (`frame`).
fn with_params(wrapper: &str, params: usize, frame: bool) -> String {
    let mut list = String::new();
    for i in 0..params {
        let _ = write!(list, ", specular_lab_param({i}u)");
    }
    let frame = if frame { ", frame.x, frame.y" } else { "" };
    wrapper
        .replace("/*PARAMS*/", &list)
        .replace("/*FRAME*/", frame)
}

/// What the wrappers need of a model's function beside its code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ModelShape {
    /// Its parameters' count.
    pub params: usize,
    /// Whether it takes the tangent frame after `h`.
    pub frame: bool,
    /// Whether it returns RGB.
    pub rgb: bool,
    /// What its value is.
    pub returns: Returns,
}

impl ModelShape {
    /// `model`'s shape.
    #[must_use]
    pub fn of(model: &ModelFile) -> Self {
        Self {
            params: model.header.params.len(),
            frame: model.takes_frame,
            rgb: model.returns_rgb,
            returns: model.header.returns,
        }
    }

    /// The generated constant and helpers the wrappers call: `specular_lab_RETURNS_BRDF`,
    /// `specular_lab_rgb` (the value as RGB: a single value grey) and `specular_lab_value` (one
    /// value: its own, or the luminance of RGB, Rec. 709 weights).
    fn helpers(self) -> String {
        let brdf = self.returns == Returns::Brdf;
        let mut text = format!("const specular_lab_RETURNS_BRDF: bool = {brdf};\n");
        if self.rgb {
            let [r, g, b] = LUMINANCE;
            let _ = write!(
                text,
                "fn specular_lab_rgb(value: vec3<f32>) -> vec3<f32> {{ return value; }}\n\
                 fn specular_lab_value(value: vec3<f32>) -> f32 {{ \
                 return dot(value, vec3<f32>({r}, {g}, {b})); }}\n"
            );
        } else {
            text.push_str(
                "fn specular_lab_rgb(value: f32) -> vec3<f32> { return vec3<f32>(value); }\n\
                 fn specular_lab_value(value: f32) -> f32 { return value; }\n",
            );
        }
        text
    }
}

/// The floor a model file shades: its WGSL first (so that naga's places in a WGSL file are the
/// user's lines), the shared files, then `floor_model.wgsl` calling it with its parameters and
/// shading its value as its header's `@returns` says, in colour for an RGB model.
#[must_use]
pub fn floor_model(model: &ModelFile) -> String {
    floor_model_of(&model.wgsl, ModelShape::of(model))
}

/// As [`floor_model`], for a source of the given shape.
#[must_use]
pub fn floor_model_of(source: &str, shape: ModelShape) -> String {
    compose(&[
        source,
        VECTORS,
        SRGB,
        FLOOR_STAGE,
        MODEL_PARAMS,
        &shape.helpers(),
        &with_params(FLOOR_MODEL, shape.params, shape.frame),
    ])
}

/// The evaluator of a model file: its WGSL first, the shared files, then `lobe_eval.wgsl`; an
/// RGB model's values are its luminance.
#[must_use]
pub fn lobe_eval(model: &ModelFile) -> String {
    lobe_eval_of(&model.wgsl, ModelShape::of(model))
}

/// As [`lobe_eval`], for a source of the given shape.
#[must_use]
pub fn lobe_eval_of(source: &str, shape: ModelShape) -> String {
    compose(&[
        source,
        VECTORS,
        MODEL_PARAMS,
        COMPUTE,
        &shape.helpers(),
        &with_params(LOBE_EVAL, shape.params, shape.frame),
    ])
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;

    /// A stand-in model file of two parameters: what the model wrappers call.
    const STAND_IN: &str = "fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, \
                            h: vec3<f32>, a: f32, b: f32) -> f32 { return a * dot(n, h) + b; }";

    /// A stand-in that takes the tangent frame after `h`.
    const FRAMED_STAND_IN: &str = "fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, \
                            h: vec3<f32>, x: vec3<f32>, y: vec3<f32>, a: f32) -> f32 \
                            { return a * dot(x, h) * dot(y, h); }";

    /// A stand-in returning RGB.
    const RGB_STAND_IN: &str = "fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, \
                            h: vec3<f32>) -> vec3<f32> { return h; }";

    /// The names of the functions `wgsl` defines.
    fn functions(wgsl: &str) -> Vec<String> {
        wgsl.lines()
            .filter_map(|line| {
                let rest = line.trim_start().strip_prefix("fn ")?;
                let end = rest.find('(')?;
                Some(rest[..end].trim().to_owned())
            })
            .collect()
    }

    /// The functions defined in more than one of `files`, with the files defining each.
    fn defined_twice(files: &[(&str, &str)]) -> BTreeMap<String, Vec<String>> {
        let mut by_name: BTreeMap<String, Vec<String>> = BTreeMap::new();
        for (path, wgsl) in files {
            for name in functions(wgsl) {
                by_name.entry(name).or_default().push((*path).to_owned());
            }
        }
        by_name.retain(|_, paths| paths.len() > 1);
        by_name
    }

    #[test]
    fn no_wgsl_function_is_defined_in_two_files() {
        // Every file under shaders/ is listed in FILES.
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
        let mut on_disk = Vec::new();
        for entry in walk(&dir) {
            let relative = entry.strip_prefix(&dir).expect("under shaders/");
            on_disk.push(relative.to_string_lossy().replace('\\', "/"));
        }
        on_disk.sort();
        let mut listed: Vec<String> = FILES.iter().map(|(p, _)| (*p).to_owned()).collect();
        // The shaders built on their own, not composed here.
        listed.extend(["fill.wgsl", "marker.wgsl", "lobe_mesh.wgsl"].map(str::to_owned));
        listed.sort();
        assert_eq!(
            on_disk, listed,
            "shaders/ and FILES (+ fill, marker, lobe_mesh) differ"
        );
        let mut all: Vec<(String, String)> = Vec::new();
        for path in on_disk {
            let text = std::fs::read_to_string(dir.join(&path)).expect("reads");
            all.push((path, text));
        }
        let files: Vec<(&str, &str)> = all.iter().map(|(p, t)| (p.as_str(), t.as_str())).collect();
        let twice = defined_twice(&files);
        assert!(twice.is_empty(), "defined in two files: {twice:?}");
    }

    #[test]
    fn the_duplicate_check_finds_a_planted_duplicate() {
        let planted = "fn specular_lab_unit_or_zero(v: vec3<f32>) -> vec3<f32> { return v; }";
        let twice = defined_twice(&[("vectors.wgsl", VECTORS), ("planted.wgsl", planted)]);
        assert_eq!(
            twice.keys().collect::<Vec<_>>(),
            ["specular_lab_unit_or_zero"]
        );
    }

    fn walk(dir: &std::path::Path) -> Vec<std::path::PathBuf> {
        let mut out = Vec::new();
        for entry in std::fs::read_dir(dir).expect("reads shaders/") {
            let path = entry.expect("entry").path();
            if path.is_dir() {
                out.extend(walk(&path));
            } else if path.extension().is_some_and(|e| e == "wgsl") {
                out.push(path);
            }
        }
        out
    }

    fn validate(label: &str, source: &str) {
        let module = naga::front::wgsl::parse_str(source)
            .unwrap_or_else(|e| panic!("{label}: {}", e.emit_to_string(source)));
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::default(),
        )
        .validate(&module)
        .unwrap_or_else(|e| panic!("{label}: {}", e.emit_to_string(source)));
    }

    #[test]
    fn every_composed_module_validates() {
        validate("floor", &floor());
        validate("stability", &stability());
        validate("difference_compose", &difference_compose());
        let shape = |params, frame, rgb, returns| ModelShape {
            params,
            frame,
            rgb,
            returns,
        };
        for returns in [Returns::Factor, Returns::Brdf] {
            let plain = shape(2, false, false, returns);
            validate("floor_model", &floor_model_of(STAND_IN, plain));
            validate("lobe_eval", &lobe_eval_of(STAND_IN, plain));
            let framed = shape(1, true, false, returns);
            validate(
                "floor_model frame",
                &floor_model_of(FRAMED_STAND_IN, framed),
            );
            validate("lobe_eval frame", &lobe_eval_of(FRAMED_STAND_IN, framed));
            let rgb = shape(0, false, true, returns);
            validate("floor_model rgb", &floor_model_of(RGB_STAND_IN, rgb));
            validate("lobe_eval rgb", &lobe_eval_of(RGB_STAND_IN, rgb));
        }
    }

    #[test]
    fn the_heat_map_colours_are_the_models() {
        let colors = heat_map_colors();
        for [r, g, b] in [PHONG_RGB, BLINN_PHONG_RGB] {
            assert!(colors.contains(&format!("vec3<f32>({r}.0, {g}.0, {b}.0)")));
        }
        // Nowhere else in the shaders are colours written by hand.
        for (path, wgsl) in FILES {
            for [r, g, b] in [PHONG_RGB, BLINN_PHONG_RGB] {
                assert!(
                    !wgsl.contains(&format!("{r}.0, {g}.0, {b}.0")),
                    "{path} writes a model colour by hand"
                );
            }
        }
    }
}
