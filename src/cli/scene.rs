//! `specular-lab scene check FILE`: validate a scene and print it as the tool resolves it.

use crate::scene::presets;
use crate::scene_io::{scene_file, scene_source};
use clap::Subcommand;

use super::Failure;

/// Scene file commands.
#[derive(Subcommand)]
pub enum SceneCommand {
    /// Validate a scene file (TOML, an exported PNG, or a preset name) and print the resolved
    /// scene, every default filled in.
    Check {
        /// The scene to check.
        #[arg(value_name = "FILE|PRESET")]
        file: String,
    },
    /// List the presets.
    Presets,
}

/// Runs a scene command.
///
/// # Errors
/// [`Failure::Usage`] naming the file, line, column and field of the first problem.
pub fn run(command: &SceneCommand) -> Result<(), Failure> {
    match command {
        SceneCommand::Check { file } => {
            let scene =
                scene_source::resolve_scene_arg(file).map_err(|e| Failure::Usage(e.to_string()))?;
            let text = scene_file::to_toml(&scene).map_err(|e| Failure::Usage(e.to_string()))?;
            println!("# {file}: valid");
            print!("{text}");
            Ok(())
        }
        SceneCommand::Presets => {
            for p in presets::PRESETS {
                println!("{:<20} {}: {}", p.name, p.title, p.description);
            }
            Ok(())
        }
    }
}
