//! A parameter of a BRDF Explorer `.brdf` file ([`super::brdf`]) and what it becomes: the
//! model's parameters (a `float` one slider, a `bool` one checkbox of 0 or 1, a `color` three
//! channels `NAME_r`, `NAME_g`, `NAME_b` of one colour picker) and, in the GLSL generated round
//! the shader block ([`super::brdf_glsl`]), a private global behind a `#define` of its name, set
//! from the generated `specular`'s arguments.

use super::RESERVED_PREFIX;
use super::header::{ParamDecl, ParamKind, ParamScale};

/// A parameter of the file, as its block declares it.
#[derive(Clone, Debug, PartialEq)]
pub enum Declared {
    /// `float NAME MIN MAX DEFAULT`.
    Float {
        /// Its name.
        name: String,
        /// The slider's smallest value.
        min: f64,
        /// Its largest.
        max: f64,
        /// Where it starts.
        default: f64,
    },
    /// `bool NAME DEFAULT`.
    Bool {
        /// Its name.
        name: String,
        /// Whether it starts on.
        default: bool,
    },
    /// `color NAME R G B`.
    Color {
        /// Its name.
        name: String,
        /// The colour it starts at, each channel in 0..1.
        rgb: [f64; 3],
    },
}

impl Declared {
    /// Its name in the file.
    #[must_use]
    pub fn name(&self) -> &str {
        match self {
            Self::Float { name, .. } | Self::Bool { name, .. } | Self::Color { name, .. } => name,
        }
    }

    /// The model parameters it becomes, in order.
    #[must_use]
    pub fn decls(&self) -> Vec<ParamDecl> {
        let decl = |name: String, min, max, default, kind| ParamDecl {
            name,
            min,
            max,
            default,
            scale: ParamScale::Linear,
            kind,
        };
        match self {
            Self::Float {
                name,
                min,
                max,
                default,
            } => vec![decl(name.clone(), *min, *max, *default, ParamKind::Float)],
            Self::Bool { name, default } => vec![decl(
                name.clone(),
                0.0,
                1.0,
                f64::from(u8::from(*default)),
                ParamKind::Bool,
            )],
            Self::Color { name, rgb } => ["r", "g", "b"]
                .iter()
                .zip(rgb)
                .enumerate()
                .map(|(channel, (suffix, value))| {
                    decl(
                        format!("{name}_{suffix}"),
                        0.0,
                        1.0,
                        *value,
                        ParamKind::Color {
                            colour: name.clone(),
                            channel,
                        },
                    )
                })
                .collect(),
        }
    }

    /// A parameter's private global and the `#define` of its name.
    #[must_use]
    pub fn declaration(&self) -> String {
        let p = RESERVED_PREFIX;
        match self {
            Self::Float { name, .. } => format!("float {p}f_{name};\n#define {name} {p}f_{name}\n"),
            Self::Bool { name, .. } => {
                format!("float {p}b_{name};\n#define {name} ({p}b_{name} != 0.0)\n")
            }
            Self::Color { name, .. } => format!("vec3 {p}c_{name};\n#define {name} {p}c_{name}\n"),
        }
    }

    /// The statement of the generated `specular` setting a parameter's global from its arguments.
    #[must_use]
    pub fn assignment(&self) -> String {
        let p = RESERVED_PREFIX;
        match self {
            Self::Float { name, .. } => format!("    {p}f_{name} = {name};\n"),
            Self::Bool { name, .. } => format!("    {p}b_{name} = {name};\n"),
            Self::Color { name, .. } => {
                format!("    {p}c_{name} = vec3({name}_r, {name}_g, {name}_b);\n")
            }
        }
    }
}
