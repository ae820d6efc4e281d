//! Perception benchmark: one 1280 x 720 frame (the toxic-spill example rendered in realistic light)
//! through the whole pipeline (tag detection, calibration, robot pose, rectification, obstacles and
//! goals), against its parts measured in the same run as baselines: tag detection alone and the
//! top-down warp alone. Single-threaded detector.
//!
//! Run with `cargo bench -p semnav-vision --bench perceive`. After criterion's report a summary prints
//! each median and its ratio to the full pipeline.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

use criterion::{criterion_group, Criterion};
use semnav_core::scenario::{load, ParseOptions};
use semnav_vision::camera::Intrinsics;
use semnav_vision::render::{render, Light, RenderOptions};
use semnav_vision::segment::rectify;
use semnav_vision::{Perceiver, VisionConfig};

#[path = "../../semnav-core/benches/support/median.rs"]
mod median;
use median::median_of;

fn frame() -> (image::RgbImage, VisionConfig) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/toxic-spill.yaml");
    let scenario = load(&path, &ParseOptions::default()).unwrap();
    let mut config = VisionConfig::for_arena(scenario.scene.arena.size_m);
    config.intrinsics = Some(Intrinsics::centred(850.0, 1280, 720));
    let options = RenderOptions {
        light: Light::Real,
        seed: 7,
        ..RenderOptions::default()
    };
    (render(&scenario.scene, &config, &options).image, config)
}

fn benches(c: &mut Criterion) {
    let (image, config) = frame();
    let mut perceiver = Perceiver::new(config.clone()).unwrap();
    let mut group = c.benchmark_group("perceive");
    group.sample_size(20);
    group.bench_function("frame 1280x720", |b| {
        b.iter(|| black_box(perceiver.perceive(black_box(&image)).unwrap()))
    });
    group.bench_function("tag detection", |b| {
        b.iter(|| black_box(perceiver.detect_tags(black_box(&image)).unwrap()))
    });
    let calibration = perceiver.perceive(&image).unwrap().calibration;
    group.bench_function("warp to top-down", |b| {
        b.iter(|| {
            black_box(rectify(
                black_box(&image),
                &calibration.floor_to_image,
                config.arena_m,
                config.segment.rectified_m_per_px,
            ))
        })
    });
    group.finish();

    let full = median_of(30, || drop(perceiver.perceive(&image).unwrap()));
    let tags = median_of(30, || drop(perceiver.detect_tags(&image).unwrap()));
    let warp = median_of(30, || {
        drop(rectify(
            &image,
            &calibration.floor_to_image,
            config.arena_m,
            config.segment.rectified_m_per_px,
        ))
    });
    let ms = |d: Duration| d.as_secs_f64() * 1000.0;
    println!("\nsummary (medians of 30, one thread):");
    println!("  whole frame       {:7.2} ms  (target < 50 ms)", ms(full));
    println!(
        "  tag detection     {:7.2} ms  whole frame / tags = {:.2}",
        ms(tags),
        ms(full) / ms(tags)
    );
    println!(
        "  top-down warp     {:7.2} ms  whole frame / warp = {:.2}",
        ms(warp),
        ms(full) / ms(warp)
    );
}

criterion_group!(perceive, benches);

fn main() {
    perceive();
    Criterion::default().configure_from_args().final_summary();
}
