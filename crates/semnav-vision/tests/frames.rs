//! Frame sources: a directory of image files (PNG and JPEG) in name order, and the synthetic source;
//! a frame read back from a file perceives like the rendered one.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use semnav_core::geometry::Point2;
use semnav_core::scene::{Pose2, Scene};
use semnav_vision::frames::{FileFrames, FrameSource, SyntheticFrames};
use semnav_vision::render::{Light, RenderOptions};
use semnav_vision::track::PoseStream;
use semnav_vision::{Perceiver, VisionConfig, VisionError};

/// The first example, its vision set-up, and realistic light without supersampling.
fn first_example_in_real_light() -> (Scene, VisionConfig, RenderOptions) {
    let scene = common::examples().remove(0).scene;
    let config = common::config_for(&scene);
    let options = RenderOptions {
        light: Light::Real,
        supersample: 1,
        ..RenderOptions::default()
    };
    (scene, config, options)
}

/// Paint floor over the square of `half_px` around `centre_px` (hiding a tag).
fn cover_with_floor(image: &mut image::RgbImage, centre_px: [f64; 2], half_px: u32) {
    let [u, v] = [centre_px[0] as u32, centre_px[1] as u32];
    for y in (v - half_px)..(v + half_px) {
        for x in (u - half_px)..(u + half_px) {
            image.put_pixel(x, y, image::Rgb([170, 162, 151]));
        }
    }
}

#[test]
fn directory_and_synthetic_frames() {
    let (scene, config, options) = first_example_in_real_light();
    let mut synthetic = SyntheticFrames::new(scene.clone(), config.clone(), options, 0..2);
    let dir = tempfile::tempdir().unwrap();
    let mut n = 0;
    while let Some(frame) = synthetic.next_frame().unwrap() {
        let ext = if n == 0 { "png" } else { "jpg" };
        frame
            .image
            .save(dir.path().join(format!("frame-{n}.{ext}")))
            .unwrap();
        n += 1;
    }
    assert_eq!(n, 2);
    std::fs::write(dir.path().join("notes.txt"), "not a frame").unwrap();
    let mut files = FileFrames::from_dir(dir.path()).unwrap();
    let mut perceiver = Perceiver::new(config).unwrap();
    let mut seen = Vec::new();
    while let Some(frame) = files.next_frame().unwrap() {
        let p = perceiver.perceive(&frame.image).unwrap();
        assert!(
            p.robot.pose.position.distance(scene.robot.pose.position) < 0.002,
            "{}",
            frame.source
        );
        assert_eq!(p.scene.obstacles.len(), scene.obstacles.len(), "{}", frame.source);
        seen.push(frame.source);
    }
    assert!(
        seen[0].ends_with("frame-0.png") && seen[1].ends_with("frame-1.jpg"),
        "{seen:?}"
    );

    let empty = tempfile::tempdir().unwrap();
    let err = FileFrames::from_dir(empty.path()).unwrap_err();
    assert!(matches!(err, VisionError::NoFrames { .. }), "{err}");
    assert!(
        err.to_string().contains(&empty.path().display().to_string()),
        "{err}"
    );
}

#[test]
fn a_hidden_calibration_tag_is_named() {
    let scene = common::examples().remove(0).scene;
    let config = common::config_for(&scene);
    let frame = semnav_vision::render::render(&scene, &config, &RenderOptions::default());
    let mut image = frame.image;
    // Cover corner tag 2 (upper right) with floor.
    let tag = config.corner_tags[2];
    let [u, v] = frame
        .camera
        .project([tag.center_m[0], tag.center_m[1], 0.0])
        .unwrap();
    cover_with_floor(&mut image, [u, v], 30);
    let err = Perceiver::new(config).unwrap().perceive(&image).unwrap_err();
    assert!(
        matches!(
            err,
            VisionError::CornerTagMissing {
                id: 2,
                found: 3,
                needed: 4
            }
        ),
        "{err}"
    );
    assert!(err.to_string().contains("calibration tag 2 not found"), "{err}");
}

#[test]
fn the_raised_tag_needs_the_intrinsics() {
    // The robot's tag rides 8 cm up: read through the floor homography it is centimetres off.
    let scene = common::generated(42);
    let config = common::config_for(&scene);
    let frame = semnav_vision::render::render(&scene, &config, &RenderOptions::default()).image;
    let truth = scene.robot.pose.position;
    let with = Perceiver::new(config.clone()).unwrap().perceive(&frame).unwrap();
    let mut floor_only = config;
    floor_only.intrinsics = None;
    let without = Perceiver::new(floor_only).unwrap().perceive(&frame).unwrap();
    let (e_with, e_without) = (
        with.robot.pose.position.distance(truth),
        without.robot.pose.position.distance(truth),
    );
    println!(
        "robot position error: {:.2} mm with intrinsics, {:.1} mm without",
        e_with * 1e3,
        e_without * 1e3
    );
    assert!(with.robot.height_corrected && !without.robot.height_corrected);
    assert!(e_with < 0.002, "{e_with}");
    assert!(e_without > 0.005, "{e_without}");
}

#[test]
fn a_pose_stream_follows_the_robot_frame_by_frame_and_goes_on_past_a_frame_without_it() {
    let (scene, config, options) = first_example_in_real_light();
    // The robot walks a diagonal, turning as it goes; frame 2 has its tag covered.
    let truth: Vec<Pose2> = (0..4)
        .map(|k| Pose2 {
            position: Point2::new(0.3 + 0.1 * f64::from(k), 0.25 + 0.08 * f64::from(k)),
            heading_rad: 0.2 + 0.3 * f64::from(k),
        })
        .collect();
    let dir = tempfile::tempdir().unwrap();
    for (k, pose) in truth.iter().enumerate() {
        let mut at = scene.clone();
        at.robot.pose = *pose;
        let frame = semnav_vision::render::render(
            &at,
            &config,
            &RenderOptions {
                seed: k as u64,
                ..options.clone()
            },
        );
        let mut image = frame.image;
        if k == 2 {
            let [u, v] = frame
                .camera
                .project([pose.position.x, pose.position.y, config.robot.height_m])
                .unwrap();
            cover_with_floor(&mut image, [u, v], 40);
        }
        image.save(dir.path().join(format!("frame-{k}.png"))).unwrap();
    }
    let perceiver = Perceiver::new(config).unwrap();
    let mut stream = PoseStream::new(FileFrames::from_dir(dir.path()).unwrap(), perceiver);
    let mut seen = Vec::new();
    while let Some(frame) = stream.next_pose().unwrap() {
        seen.push(frame);
    }
    assert_eq!(seen.len(), 4);
    for (k, (frame, pose)) in seen.iter().zip(&truth).enumerate() {
        assert!(
            frame.source.ends_with(&format!("frame-{k}.png")),
            "{}",
            frame.source
        );
        if k == 2 {
            let err = frame.pose.as_ref().unwrap_err();
            assert!(matches!(err, VisionError::RobotTagMissing { .. }), "{err}");
            continue;
        }
        let got = frame.pose.as_ref().unwrap().pose;
        let error_m = got.position.distance(pose.position);
        let heading_error_rad = (got.heading_rad - pose.heading_rad).sin().abs();
        assert!(error_m < 0.002, "frame {k}: {error_m} m off");
        assert!(
            heading_error_rad < 1f64.to_radians(),
            "frame {k}: {heading_error_rad} rad off"
        );
    }
}
