//! The shading language a model file is written in, told by its file name: `.glsl` is GLSL,
//! `.brdf` a BRDF Explorer file (GLSL in a container, [`super::brdf`]), anything else WGSL (as
//! every model file was before GLSL came).

use std::path::Path;

use super::ENTRY_FUNCTION;
use super::header::Header;

/// The language of a model file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ModelLanguage {
    /// WGSL, used as written.
    Wgsl,
    /// GLSL, translated to WGSL by naga's GLSL front end and WGSL back end.
    Glsl,
    /// A BRDF Explorer `.brdf` file: its parameter block, and a GLSL `BRDF` function translated
    /// as GLSL is.
    Brdf,
}

/// The file extensions of model files, one per language: the file dialogs' filter and drops.
pub const MODEL_EXTENSIONS: [&str; 3] = ["wgsl", "glsl", "brdf"];

impl ModelLanguage {
    /// The language of the file named `origin`: GLSL for a `.glsl` name, a BRDF Explorer file
    /// for a `.brdf` one (any case), else WGSL.
    #[must_use]
    pub fn of_origin(origin: &str) -> Self {
        let extension = Path::new(origin).extension();
        let is = |name: &str| extension.is_some_and(|e| e.eq_ignore_ascii_case(name));
        if is("glsl") {
            Self::Glsl
        } else if is("brdf") {
            Self::Brdf
        } else {
            Self::Wgsl
        }
    }

    /// Its name, as messages and the panel show it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Wgsl => "WGSL",
            Self::Glsl => "GLSL",
            Self::Brdf => "BRDF Explorer .brdf",
        }
    }

    /// The signature every model's function has in this language, with `header`'s parameters
    /// after `h`.
    #[must_use]
    pub fn signature(self, header: &Header) -> String {
        let (vector, scalar) = (self.vec3(), self.float());
        let mut arguments = Vec::new();
        for name in ["n", "l", "v", "h"] {
            arguments.push(self.argument(name, vector));
        }
        for param in &header.params {
            arguments.push(self.argument(&param.name, scalar));
        }
        let arguments = arguments.join(", ");
        match self {
            Self::Wgsl => format!("fn {ENTRY_FUNCTION}({arguments}) -> {scalar}"),
            Self::Glsl | Self::Brdf => format!("{scalar} {ENTRY_FUNCTION}({arguments})"),
        }
    }

    /// How this language spells a three-component float vector.
    #[must_use]
    pub fn vec3(self) -> &'static str {
        match self {
            Self::Wgsl => "vec3<f32>",
            Self::Glsl | Self::Brdf => "vec3",
        }
    }

    /// How this language spells a 32-bit float.
    #[must_use]
    pub fn float(self) -> &'static str {
        match self {
            Self::Wgsl => "f32",
            Self::Glsl | Self::Brdf => "float",
        }
    }

    fn argument(self, name: &str, ty: &str) -> String {
        match self {
            Self::Wgsl => format!("{name}: {ty}"),
            Self::Glsl | Self::Brdf => format!("{ty} {name}"),
        }
    }
}

/// Whether `path` names a model file: its extension is one of [`MODEL_EXTENSIONS`] (any case).
#[must_use]
pub fn is_model_path(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| MODEL_EXTENSIONS.iter().any(|m| e.eq_ignore_ascii_case(m)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_extension_decides_the_language() {
        assert_eq!(ModelLanguage::of_origin("a/lobe.glsl"), ModelLanguage::Glsl);
        assert_eq!(ModelLanguage::of_origin("LOBE.GLSL"), ModelLanguage::Glsl);
        assert_eq!(ModelLanguage::of_origin("lobe.wgsl"), ModelLanguage::Wgsl);
        assert_eq!(ModelLanguage::of_origin("fuzz-input"), ModelLanguage::Wgsl);
        assert_eq!(ModelLanguage::of_origin("d/Ward.BRDF"), ModelLanguage::Brdf);
        assert!(is_model_path(Path::new("ward.brdf")));
        assert!(is_model_path(Path::new("x/Lobe.GLSL")));
        assert!(is_model_path(Path::new("lobe.wgsl")));
        assert!(!is_model_path(Path::new("scene.toml")));
    }

    #[test]
    fn each_language_spells_the_signature_its_own_way() {
        let header =
            super::super::header::parse_header("// @model M\n// @param k 0..1 = 0.5 linear\n", "m")
                .expect("header");
        assert_eq!(
            ModelLanguage::Glsl.signature(&header),
            "float specular(vec3 n, vec3 l, vec3 v, vec3 h, float k)"
        );
        assert_eq!(
            ModelLanguage::Wgsl.signature(&header),
            "fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, k: f32) -> f32"
        );
    }
}
