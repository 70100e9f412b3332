//! specular-lab: explore Phong and Blinn-Phong specular lighting on the chapter's wooden floor.

pub mod scene;
pub mod shading;
