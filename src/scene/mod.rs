//! The scene: the one input of every renderer, plot and report.
//!
//! A [`Scene`] is plain data. The app edits one, the CLI builds one from its flags, and every
//! renderer (GPU floor, CPU reference, falloff plots) reads nothing else. The defaults are the
//! numbers of the `LearnOpenGL` "Advanced Lighting" demo.

use std::collections::BTreeMap;
use std::path::PathBuf;

use glam::{DMat4, DVec3, Mat4, Vec3};
use serde::{Deserialize, Serialize};

use crate::shading::{MAX_SHININESS, Model, linear_to_srgb};

pub mod model_colors;
pub mod presets;

/// The chapter's clear colour, 0.1 grey.
pub const CLEAR_GREY: f64 = 0.1;

/// How colours are treated on their way through the lighting.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ColorMode {
    /// As the chapter does: light the texel values as stored and write the result unencoded.
    #[default]
    Legacy,
    /// Decode the texture from sRGB to linear, light in linear, encode the output to sRGB.
    Srgb,
}

impl ColorMode {
    /// Both modes, in the order the tool lists them.
    pub const ALL: [Self; 2] = [Self::Legacy, Self::Srgb];

    /// The name shown to users and accepted by the CLI.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Legacy => "legacy",
            Self::Srgb => "srgb",
        }
    }

    /// The clear colour of this mode, as written to the target.
    #[must_use]
    pub fn clear_value(self) -> f64 {
        match self {
            Self::Legacy => CLEAR_GREY,
            Self::Srgb => linear_to_srgb(CLEAR_GREY),
        }
    }
}

/// How the viewport compares the two models.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ViewMode {
    /// One viewport shaded by [`Scene::model`].
    #[default]
    Single,
    /// Phong on the left, Blinn-Phong on the right, one shared camera.
    SideBySide,
    /// One viewport split by a draggable vertical divider: Phong left, Blinn-Phong right.
    Wipe,
    /// A signed heat map of Phong − Blinn-Phong (specular part).
    Difference,
}

impl ViewMode {
    /// All modes, in the order of keys 1–4.
    pub const ALL: [Self; 4] = [Self::Single, Self::SideBySide, Self::Wipe, Self::Difference];

    /// The name shown to users.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Single => "single",
            Self::SideBySide => "side by side",
            Self::Wipe => "wipe",
            Self::Difference => "difference",
        }
    }
}

/// The comparison settings of the view.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct View {
    /// Single, side by side, wipe or difference.
    pub mode: ViewMode,
    /// Position of the wipe divider as a fraction of the viewport width, in [0, 1].
    pub wipe_position: f32,
    /// Full scale of the difference heat map (|Phong − Blinn-Phong| that maps to full colour).
    pub difference_scale: f32,
    /// The model on the left of side by side, wipe and difference (Phong unless chosen; not
    /// written when it is, so files and PNGs of the two built-in models read as before).
    #[serde(skip_serializing_if = "ModelChoice::is_phong")]
    pub left: ModelChoice,
    /// The model on the right of side by side, wipe and difference (Blinn-Phong unless chosen,
    /// and then not written).
    #[serde(skip_serializing_if = "ModelChoice::is_blinn_phong")]
    pub right: ModelChoice,
}

impl Default for View {
    fn default() -> Self {
        Self {
            mode: ViewMode::Single,
            wipe_position: 0.5,
            difference_scale: 0.3,
            left: ModelChoice::Builtin(Model::Phong),
            right: ModelChoice::Builtin(Model::BlinnPhong),
        }
    }
}

/// The most model files a scene holds at once.
pub const MAX_MODEL_FILES: usize = 4;

/// A model that can shade a side of the view: a built-in one, or one of the scene's model files
/// ([`Scene::model_files`], by index). Written `"phong"`, `"blinn-phong"` or `"model_files[0]"`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ModelChoice {
    /// Phong or Blinn-Phong.
    Builtin(Model),
    /// The scene's model file at this index of [`Scene::model_files`].
    File(usize),
}

// serde's `skip_serializing_if` hands these a reference.
#[allow(clippy::trivially_copy_pass_by_ref)]
impl ModelChoice {
    /// Whether this is the built-in Phong (the default left side).
    #[must_use]
    pub fn is_phong(&self) -> bool {
        *self == Self::Builtin(Model::Phong)
    }

    /// Whether this is the built-in Blinn-Phong (the default right side).
    #[must_use]
    pub fn is_blinn_phong(&self) -> bool {
        *self == Self::Builtin(Model::BlinnPhong)
    }
}

impl std::fmt::Display for ModelChoice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Builtin(Model::Phong) => f.write_str("phong"),
            Self::Builtin(Model::BlinnPhong) => f.write_str("blinn-phong"),
            Self::File(index) => write!(f, "model_files[{index}]"),
        }
    }
}

impl std::str::FromStr for ModelChoice {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        match text {
            "phong" => Ok(Self::Builtin(Model::Phong)),
            "blinn-phong" => Ok(Self::Builtin(Model::BlinnPhong)),
            _ => text
                .strip_prefix("model_files[")
                .and_then(|rest| rest.strip_suffix(']'))
                .and_then(|index| index.parse::<usize>().ok())
                .filter(|&index| index < MAX_MODEL_FILES)
                .map(Self::File)
                .ok_or_else(|| {
                    format!(
                        "expected \"phong\", \"blinn-phong\" or \"model_files[N]\" with N \
                         below {MAX_MODEL_FILES}, found \"{text}\""
                    )
                }),
        }
    }
}

impl Serialize for ModelChoice {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for ModelChoice {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let text = String::deserialize(deserializer)?;
        text.parse().map_err(serde::de::Error::custom)
    }
}

/// The pixel column of the wipe divider: columns left of it show Phong.
#[must_use]
pub fn wipe_divider(position: f32, width: u32) -> u32 {
    ((f64::from(position.clamp(0.0, 1.0)) * f64::from(width)).round() as u32).min(width)
}

/// A fly camera as in the chapter: a position and Euler angles (degrees).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Camera {
    /// Eye position in world space.
    pub position: Vec3,
    /// Heading in degrees; −90 looks along −z.
    pub yaw_deg: f32,
    /// Elevation in degrees, within ±89.
    pub pitch_deg: f32,
    /// Vertical field of view in degrees.
    pub fov_y_deg: f32,
    /// Near clip distance.
    pub near: f32,
    /// Far clip distance.
    pub far: f32,
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            position: Vec3::new(0.0, 0.0, 3.0),
            yaw_deg: -90.0,
            pitch_deg: 0.0,
            fov_y_deg: 45.0,
            near: 0.1,
            far: 100.0,
        }
    }
}

impl Camera {
    /// The largest pitch the camera takes, so that the view never flips over the pole.
    pub const MAX_PITCH_DEG: f32 = 89.0;

    /// The unit viewing direction, in f64 (the f32 one is its rounding).
    #[must_use]
    pub fn front_f64(&self) -> DVec3 {
        let yaw = f64::from(self.yaw_deg).to_radians();
        let pitch = f64::from(self.pitch_deg).to_radians();
        DVec3::new(
            yaw.cos() * pitch.cos(),
            pitch.sin(),
            yaw.sin() * pitch.cos(),
        )
        .normalize()
    }

    /// The unit viewing direction.
    #[must_use]
    pub fn front(&self) -> Vec3 {
        self.front_f64().as_vec3()
    }

    /// World-to-clip matrix in f64, for the CPU reference and for picking.
    #[must_use]
    pub fn view_projection_f64(&self, aspect: f64) -> DMat4 {
        let eye = self.position.as_dvec3();
        let view = glam::dcamera::rh::view::look_to_mat4(eye, self.front_f64(), DVec3::Y);
        // wgpu's clip space: depth in [0, 1].
        let projection = glam::dcamera::rh::proj::directx::perspective(
            f64::from(self.fov_y_deg).to_radians(),
            aspect,
            f64::from(self.near),
            f64::from(self.far),
        );
        projection * view
    }

    /// World-to-clip matrix for the GPU (wgpu clip space, depth 0..1).
    #[must_use]
    pub fn view_projection(&self, aspect: f64) -> Mat4 {
        self.view_projection_f64(aspect).as_mat4()
    }
}

/// The point light. White, no attenuation, as in the chapter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Light {
    /// Position in world space.
    pub position: Vec3,
}

impl Default for Light {
    fn default() -> Self {
        Self {
            position: Vec3::ZERO,
        }
    }
}

/// The floor: a square in the plane y = `height`, normal +y.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Floor {
    /// Edge length of the square, centred on the origin.
    pub size: f32,
    /// Height of the floor plane.
    pub height: f32,
    /// How often the texture repeats along each edge.
    pub texture_repeat: f32,
    /// Whether the floor is textured; an untextured floor has albedo 1 (white).
    pub textured: bool,
    /// A texture file to use instead of the embedded wood (PNG or JPEG).
    pub texture_path: Option<PathBuf>,
}

impl Default for Floor {
    fn default() -> Self {
        Self {
            size: 20.0,
            height: -0.5,
            texture_repeat: 10.0,
            textured: true,
            texture_path: None,
        }
    }
}

/// Material strengths and the two exponents.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Material {
    /// Ambient strength: ambient = `ambient` · albedo.
    pub ambient: f32,
    /// Specular strength: specular = `specular_strength` · lobe (white, not textured).
    pub specular_strength: f32,
    /// Phong exponent.
    pub phong_shininess: f32,
    /// Blinn-Phong exponent.
    pub blinn_phong_shininess: f32,
    /// Multiply each lobe by its energy-normalization factor.
    pub normalized: bool,
    /// Keep the Blinn-Phong exponent at `link_ratio` × the Phong exponent.
    pub link: bool,
    /// The ratio kept by `link` (the chapter's rule of thumb is 2–4).
    pub link_ratio: f32,
}

impl Default for Material {
    fn default() -> Self {
        Self {
            ambient: 0.05,
            specular_strength: 0.3,
            phong_shininess: 8.0,
            blinn_phong_shininess: 32.0,
            normalized: false,
            link: false,
            link_ratio: 4.0,
        }
    }
}

impl Material {
    /// The exponent of `model`.
    #[must_use]
    pub fn shininess(&self, model: Model) -> f32 {
        match model {
            Model::Phong => self.phong_shininess,
            Model::BlinnPhong => self.blinn_phong_shininess,
        }
    }

    /// The exponent of `model`, for editing.
    pub fn shininess_mut(&mut self, model: Model) -> &mut f32 {
        match model {
            Model::Phong => &mut self.phong_shininess,
            Model::BlinnPhong => &mut self.blinn_phong_shininess,
        }
    }
}

/// A model file (a user's lobe in WGSL) the scene holds, by reference: plain data, read and
/// checked where it is used (`model_file::scene_ref`). A [`ModelChoice::File`] shows it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelFileRef {
    /// The file. In a scene file a relative path is relative to the scene file's folder.
    pub path: PathBuf,
    /// Values of its parameters by name; a parameter left out takes its header's default.
    #[serde(default)]
    pub params: BTreeMap<String, f64>,
    /// The model's source, as exported PNGs carry it: when present it is used instead of the
    /// file, so the exact lobe comes back without it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// What the floor multiplies the model's specular value by, on top of the material's
    /// specular strength: 1 unless "also match the peak" of a fit set it, so that the fitted
    /// lobe peaks as bright as the lobe it was fitted to. The floor profile plot follows it;
    /// the falloff and polar plots and the model check take the model as its file defines it.
    #[serde(
        default = "unit_specular_scale",
        skip_serializing_if = "is_unit_specular_scale"
    )]
    pub specular_scale: f64,
}

impl ModelFileRef {
    /// Checks the reference as the scene at `model_files[index]` holds it: a path, finite
    /// values and a specular scale above 0.
    ///
    /// # Errors
    /// [`SceneError`] naming the field (`model_files[index].…`) and what is wrong.
    pub fn validate(&self, index: usize) -> Result<(), SceneError> {
        let model = self;
        if model.path.as_os_str().is_empty() {
            return Err(SceneError::new(
                format!("model_files[{index}].path"),
                "expected the path of a model file (.wgsl or .glsl), found an empty string",
            ));
        }
        if !(model.specular_scale.is_finite() && model.specular_scale > 0.0) {
            return Err(SceneError::new(
                format!("model_files[{index}].specular_scale"),
                format!(
                    "expected a finite number above 0, found {}",
                    model.specular_scale
                ),
            ));
        }
        for (name, value) in &model.params {
            if !value.is_finite() {
                return Err(SceneError::new(
                    format!("model_files[{index}].params.{name}"),
                    format!("expected a finite number, found {value}"),
                ));
            }
        }
        Ok(())
    }
}

/// A model file's specular scale when none is given: the model as its file defines it.
#[must_use]
pub fn unit_specular_scale() -> f64 {
    1.0
}

// Serde's `skip_serializing_if` takes the field by reference.
#[allow(clippy::trivially_copy_pass_by_ref)]
fn is_unit_specular_scale(scale: &f64) -> bool {
    (*scale - 1.0).abs() < f64::EPSILON
}

/// Everything a render depends on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Scene {
    /// The viewer.
    pub camera: Camera,
    /// The point light.
    pub light: Light,
    /// The floor geometry and texture.
    pub floor: Floor,
    /// Strengths and exponents.
    pub material: Material,
    /// The built-in model that shades the floor in single view (unless `shown_model_file`
    /// names a model file), and whose exponent the plots and the B key follow.
    pub model: Model,
    /// Legacy (as the chapter) or sRGB-correct colour handling.
    pub color_mode: ColorMode,
    /// Draw a small marker where the light is.
    pub show_light_marker: bool,
    /// How the two models are compared.
    pub view: View,
    /// The model files loaded (at most [`MAX_MODEL_FILES`]), with their parameter values.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub model_files: Vec<ModelFileRef>,
    /// The index in `model_files` of the model file shown in single view in place of `model`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shown_model_file: Option<usize>,
}

impl Default for Scene {
    fn default() -> Self {
        Self {
            camera: Camera::default(),
            light: Light::default(),
            floor: Floor::default(),
            material: Material::default(),
            model: Model::default(),
            color_mode: ColorMode::default(),
            show_light_marker: true,
            view: View::default(),
            model_files: Vec::new(),
            shown_model_file: None,
        }
    }
}

/// A scene value outside what the tool accepts. The message names the field.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{field}: {problem}")]
pub struct SceneError {
    /// Dotted path of the field, e.g. `light.position.y`.
    pub field: String,
    /// What is wrong and what is allowed.
    pub problem: String,
}

impl SceneError {
    fn new(field: impl Into<String>, problem: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            problem: problem.into(),
        }
    }
}

/// The largest coordinate accepted for positions: far beyond any useful view of a 20 m floor.
pub const MAX_COORDINATE: f32 = 1e4;

fn check_range(field: &str, value: f32, min: f32, max: f32) -> Result<(), SceneError> {
    if value.is_finite() && (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(SceneError::new(
            field,
            format!("expected a finite number in [{min}, {max}], found {value}"),
        ))
    }
}

fn check_open_range(field: &str, value: f32, min: f32, max: f32) -> Result<(), SceneError> {
    if value.is_finite() && value > min && value <= max {
        Ok(())
    } else {
        Err(SceneError::new(
            field,
            format!("expected a finite number in ({min}, {max}], found {value}"),
        ))
    }
}

fn check_position(field: &str, p: Vec3) -> Result<(), SceneError> {
    for (axis, value) in ["x", "y", "z"].iter().zip(p.to_array()) {
        check_range(
            &format!("{field}.{axis}"),
            value,
            -MAX_COORDINATE,
            MAX_COORDINATE,
        )?;
    }
    Ok(())
}

impl Scene {
    /// The light position as the GPU receives it.
    #[must_use]
    pub fn light_position(&self) -> Vec3 {
        self.light.position
    }

    /// The exponent of the model that shades the floor.
    #[must_use]
    pub fn shininess(&self) -> f32 {
        self.material.shininess(self.model)
    }

    /// The models this scene shows: the one model in single view, both otherwise.
    #[must_use]
    pub fn models_shown(&self) -> Vec<Model> {
        match self.view.mode {
            ViewMode::Single => vec![self.model],
            _ => Model::ALL.to_vec(),
        }
    }

    /// What shades the single view: the shown model file, else `model`.
    #[must_use]
    pub fn single_choice(&self) -> ModelChoice {
        self.shown_model_file
            .map_or(ModelChoice::Builtin(self.model), ModelChoice::File)
    }

    /// What shades each side of the view, left then right: the single view's model twice, the
    /// chosen pair in side by side, wipe and difference (left − right; Phong | Blinn-Phong
    /// unless chosen).
    #[must_use]
    pub fn side_choices(&self) -> [ModelChoice; 2] {
        match self.view.mode {
            ViewMode::Single => [self.single_choice(); 2],
            ViewMode::SideBySide | ViewMode::Wipe | ViewMode::Difference => {
                [self.view.left, self.view.right]
            }
        }
    }

    /// The choices the view shows, each once, left first.
    #[must_use]
    pub fn choices_shown(&self) -> Vec<ModelChoice> {
        let [left, right] = self.side_choices();
        if left == right {
            vec![left]
        } else {
            vec![left, right]
        }
    }

    /// The model files a removal of `model_files[index]` leaves, every choice renumbered: a
    /// choice of the removed file falls back to the built-in model of its place.
    pub fn remove_model_file(&mut self, index: usize) {
        if index >= self.model_files.len() {
            return;
        }
        self.model_files.remove(index);
        let renumber = |choice: ModelChoice, fallback: Model| match choice {
            ModelChoice::File(i) if i == index => ModelChoice::Builtin(fallback),
            ModelChoice::File(i) if i > index => ModelChoice::File(i - 1),
            other => other,
        };
        self.view.left = renumber(self.view.left, Model::Phong);
        self.view.right = renumber(self.view.right, Model::BlinnPhong);
        self.shown_model_file = match self.shown_model_file {
            Some(i) if i == index => None,
            Some(i) if i > index => Some(i - 1),
            other => other,
        };
    }

    /// Applies the link between the exponents, if set: Blinn-Phong = ratio × Phong, within the
    /// accepted range.
    pub fn apply_link(&mut self) {
        let m = &mut self.material;
        if m.link {
            m.blinn_phong_shininess =
                (m.link_ratio * m.phong_shininess).clamp(0.0, MAX_SHININESS as f32);
        }
    }

    /// Checks every value against the accepted ranges; never clamps.
    ///
    /// # Errors
    /// The first offending field, named by its dotted path.
    pub fn validate(&self) -> Result<(), SceneError> {
        let c = &self.camera;
        check_position("camera.position", c.position)?;
        check_range("camera.yaw_deg", c.yaw_deg, -1e6, 1e6)?;
        check_range(
            "camera.pitch_deg",
            c.pitch_deg,
            -Camera::MAX_PITCH_DEG,
            Camera::MAX_PITCH_DEG,
        )?;
        check_range("camera.fov_y_deg", c.fov_y_deg, 1.0, 170.0)?;
        check_open_range("camera.near", c.near, 0.0, 1e3)?;
        if !(c.far.is_finite() && c.far > c.near && c.far <= 1e6) {
            return Err(SceneError::new(
                "camera.far",
                format!(
                    "expected a finite number above camera.near ({}) and at most 1e6, found {}",
                    c.near, c.far
                ),
            ));
        }
        check_position("light.position", self.light.position)?;
        let f = &self.floor;
        check_open_range("floor.size", f.size, 0.0, 2.0 * MAX_COORDINATE)?;
        check_range("floor.height", f.height, -MAX_COORDINATE, MAX_COORDINATE)?;
        check_open_range("floor.texture_repeat", f.texture_repeat, 0.0, 1e4)?;
        let m = &self.material;
        check_range("material.ambient", m.ambient, 0.0, 1.0)?;
        check_range(
            "material.specular_strength",
            m.specular_strength,
            0.0,
            100.0,
        )?;
        let max_n = MAX_SHININESS as f32;
        check_range("material.phong_shininess", m.phong_shininess, 0.0, max_n)?;
        check_range(
            "material.blinn_phong_shininess",
            m.blinn_phong_shininess,
            0.0,
            max_n,
        )?;
        check_range("material.link_ratio", m.link_ratio, 0.01, 100.0)?;
        check_range("view.wipe_position", self.view.wipe_position, 0.0, 1.0)?;
        check_open_range(
            "view.difference_scale",
            self.view.difference_scale,
            0.0,
            100.0,
        )?;
        if self.model_files.len() > MAX_MODEL_FILES {
            return Err(SceneError::new(
                "model_files",
                format!(
                    "at most {MAX_MODEL_FILES} model files, found {}",
                    self.model_files.len()
                ),
            ));
        }
        for (index, model) in self.model_files.iter().enumerate() {
            model.validate(index)?;
        }
        let files = self.model_files.len();
        let missing = |index: usize| {
            format!("model_files[{index}] is not there: the scene has {files} model files")
        };
        if let Some(index) = self.shown_model_file
            && index >= files
        {
            return Err(SceneError::new("shown_model_file", missing(index)));
        }
        for (field, choice) in [
            ("view.left", self.view.left),
            ("view.right", self.view.right),
        ] {
            if let ModelChoice::File(index) = choice
                && index >= files
            {
                return Err(SceneError::new(field, missing(index)));
            }
        }
        Ok(())
    }
}

/// The floor's world position for texture coordinate `uv`, and the inverse: the chapter's
/// layout (u grows with +x, v grows toward −z, the first image row at v = 0).
#[must_use]
pub fn floor_uv(floor: &Floor, x: f64, z: f64) -> (f64, f64) {
    let size = f64::from(floor.size);
    let repeat = f64::from(floor.texture_repeat);
    let u = (x / size + 0.5) * repeat;
    let v = (0.5 - z / size) * repeat;
    (u, v)
}

#[cfg(test)]
mod tests {
    // Defaults are exact literals: compared exactly on purpose.
    #![allow(clippy::float_cmp)]

    use super::*;

    #[test]
    fn defaults_are_the_chapter() {
        let s = Scene::default();
        assert_eq!(s.camera.position, Vec3::new(0.0, 0.0, 3.0));
        assert!((s.camera.front() - Vec3::NEG_Z).length() < 1e-6);
        assert_eq!(s.material.phong_shininess, 8.0);
        assert_eq!(s.material.blinn_phong_shininess, 32.0);
        assert_eq!(s.floor.height, -0.5);
        assert_eq!(s.light.position, Vec3::ZERO);
        s.validate().expect("the default scene is valid");
    }

    #[test]
    fn errors_name_the_field() {
        let mut s = Scene::default();
        s.light.position.y = f32::NAN;
        let e = s.validate().expect_err("NaN is refused");
        assert_eq!(e.field, "light.position.y");
        assert!(e.to_string().contains("found NaN"), "{e}");
        let mut s = Scene::default();
        s.material.phong_shininess = -1.0;
        assert_eq!(
            s.validate().expect_err("negative").field,
            "material.phong_shininess"
        );
    }

    #[test]
    fn chapter_texture_layout() {
        let f = Floor::default();
        assert_eq!(floor_uv(&f, -10.0, 10.0), (0.0, 0.0));
        assert_eq!(floor_uv(&f, 10.0, -10.0), (10.0, 10.0));
    }
}
