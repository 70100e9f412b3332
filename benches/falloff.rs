//! Cost of the falloff plots' curves: the angular falloff at low, high and the highest
//! shininess, and the floor profile of the default scene, each with the plots' 2000 points.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use specular_lab::analysis::falloff::angular_falloff;
use specular_lab::analysis::profile::floor_profile;
use specular_lab::scene::Scene;
use specular_lab::shading::Model;

fn angular(c: &mut Criterion) {
    for model in Model::ALL {
        for shininess in [8.0, 1e4, 1e7] {
            let name = format!("angular_falloff/{}/n={shininess:e}", model.name());
            c.bench_function(&name, |b| {
                b.iter(|| {
                    angular_falloff(
                        black_box(model),
                        black_box(shininess),
                        black_box(false),
                        black_box(2000),
                    )
                });
            });
        }
    }
}

fn floor(c: &mut Criterion) {
    let scene = Scene::default();
    for model in Model::ALL {
        let name = format!("floor_profile/{}/default-scene", model.name());
        c.bench_function(&name, |b| {
            b.iter(|| floor_profile(black_box(&scene), black_box(model), black_box(2000)));
        });
    }
}

criterion_group!(benches, angular, floor);
criterion_main!(benches);
