//! Set-ups that leave a plot or the view empty for a reason the user can fix, each with the one
//! line the app shows where the emptiness is seen. Pure, no UI types.

use crate::scene::Scene;

/// Why the light lights nothing, or the floor profile has no line to show.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightSetup {
    /// The light is at or below the floor plane: N·L ≤ 0 everywhere, nothing is lit.
    BelowFloor,
    /// The light's foot point lies outside the floor's square: the profile's line through it
    /// may miss the floor.
    BeyondEdge,
}

impl LightSetup {
    /// The set-up of `scene`'s light, if it is one of the impossible ones; below the floor
    /// wins over beyond the edge.
    #[must_use]
    pub fn of(scene: &Scene) -> Option<Self> {
        let light = scene.light.position;
        let half = 0.5 * scene.floor.size;
        if light.y <= scene.floor.height {
            Some(Self::BelowFloor)
        } else if light.x.abs() > half || light.z.abs() > half {
            Some(Self::BeyondEdge)
        } else {
            None
        }
    }

    /// One line for the user: what is wrong and how to fix it.
    #[must_use]
    pub fn explanation(self) -> &'static str {
        match self {
            Self::BelowFloor => {
                "The light is at or below the floor: nothing is lit. Raise light y above it."
            }
            Self::BeyondEdge => {
                "The light is beyond the floor's edge: the line through its foot point misses \
                 the floor. Bring light x and z back over it."
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_chapter_light_is_fine_and_the_impossible_ones_are_named() {
        let mut scene = Scene::default();
        assert_eq!(LightSetup::of(&scene), None);
        scene.light.position.y = scene.floor.height;
        assert_eq!(LightSetup::of(&scene), Some(LightSetup::BelowFloor));
        scene.light.position.y = 1.0;
        scene.light.position.x = 0.5 * scene.floor.size + 1.0;
        assert_eq!(LightSetup::of(&scene), Some(LightSetup::BeyondEdge));
    }
}
