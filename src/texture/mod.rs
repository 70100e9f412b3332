//! The floor's albedo: loading it ([`load`]: the embedded wood or a user's file) and its mip
//! chain with the CPU trilinear sampler that mirrors the GPU's ([`mip_chain`]). Both the GPU
//! floor and the CPU reference take their texels from here.

pub mod load;
pub mod mip_chain;

pub use load::{
    TextureError, decode_texture, embedded_wood, fit_to_limit, load_albedo, load_texture_file,
};
pub use mip_chain::{ColorSpace, MipChain};
