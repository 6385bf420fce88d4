//! The animation played by a real browser: headless Chromium takes
//! screenshots at two times, and the pictures must show the arm in two places
//! and the tip on the path it traces.
//!
//! The times are chosen without script: the test writes the SVG with one
//! period lasting 10⁵ s and the animations begun `start_at` periods in the
//! past, so the frame at `start_at` is on screen at load and stays there (to
//! 10⁻⁵ of a period per second) while Chromium takes its picture.
//!
//! The same for a spatial arm in three orthographic views: in each view the
//! arm is where the frame puts it and the tip is drawn on the projected path.
//!
//! Skipped (passing, with the reason printed) where /usr/bin/chromium is absent.

use cyclik_figures::{
    AnimatedSvg, Animation, ArmTrack, PALETTE, SpatialTrack, TIP, View, ViewsAnimation, animate,
    animate_views,
};
use std::path::{Path, PathBuf};
use std::process::Command;

const CHROMIUM: &str = "/usr/bin/chromium";
const L1: f64 = 1.0;
const L2: f64 = 0.8;
const CENTER: (f64, f64) = (1.1, 0.4);
const RADIUS: f64 = 0.35;

fn tip_at(t: f64) -> (f64, f64) {
    let a = std::f64::consts::TAU * t;
    (CENTER.0 + RADIUS * a.cos(), CENTER.1 + RADIUS * a.sin())
}

/// A two-link arm whose tip runs round the circle (elbow up).
fn arm_at(t: f64) -> Vec<(f64, f64)> {
    let (x, y) = tip_at(t);
    let c2 = ((x * x + y * y - L1 * L1 - L2 * L2) / (2.0 * L1 * L2)).clamp(-1.0, 1.0);
    let q2 = -c2.acos();
    let q1 = y.atan2(x) - (L2 * q2.sin()).atan2(L1 + L2 * q2.cos());
    let elbow = (L1 * q1.cos(), L1 * q1.sin());
    vec![(0.0, 0.0), elbow, (x, y)]
}

fn animation(start_at: f64) -> Animation {
    let times: Vec<f64> = (0..=60).map(|k| k as f64 / 60.0).collect();
    let frames = times.iter().map(|t| arm_at(*t)).collect();
    let path = (0..=200).map(|k| tip_at(k as f64 / 200.0)).collect();
    let mut a = Animation::new(
        "test arm",
        times,
        path,
        vec![ArmTrack {
            label: "two links".into(),
            frames,
            color: PALETTE[0],
        }],
    );
    a.seconds_per_period = 1e5;
    a.start_at = start_at;
    a
}

fn screenshot(svg: &Path, png: &Path, size: (f64, f64)) -> Result<(), String> {
    let profile = std::env::temp_dir().join(format!(
        "cyclik-chromium-{}-{}",
        std::process::id(),
        png.file_stem().unwrap().to_string_lossy()
    ));
    let out = Command::new(CHROMIUM)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--hide-scrollbars",
            "--force-device-scale-factor=1",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(format!("--window-size={},{}", size.0, size.1))
        .arg(format!("--screenshot={}", png.display()))
        .arg(format!("file://{}", svg.display()))
        .output()
        .map_err(|e| e.to_string())?;
    let _ = std::fs::remove_dir_all(&profile);
    if !png.exists() {
        return Err(format!(
            "no screenshot: {}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(())
}

struct Image {
    w: usize,
    h: usize,
    rgb: Vec<[u8; 3]>,
}

impl Image {
    fn at(&self, x: f64, y: f64) -> [u8; 3] {
        let (x, y) = (x.round() as usize, y.round() as usize);
        self.rgb[y.min(self.h - 1) * self.w + x.min(self.w - 1)]
    }
}

fn decode(path: &Path) -> Image {
    let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    assert!(
        channels >= 3,
        "colour PNG expected, got {:?}",
        info.color_type
    );
    let rgb = buf[..info.buffer_size()]
        .chunks(channels)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    Image {
        w: info.width as usize,
        h: info.height as usize,
        rgb,
    }
}

fn near(c: [u8; 3], want: (u8, u8, u8), tol: i32) -> bool {
    (c[0] as i32 - want.0 as i32).abs() <= tol
        && (c[1] as i32 - want.1 as i32).abs() <= tol
        && (c[2] as i32 - want.2 as i32).abs() <= tol
}

fn dist_to_polyline(p: (f64, f64), line: &[(f64, f64)]) -> f64 {
    line.windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / (dx * dx + dy * dy).max(1e-12))
                .clamp(0.0, 1.0);
            ((p.0 - a.0 - t * dx).powi(2) + (p.1 - a.1 - t * dy).powi(2)).sqrt()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Screenshots of the documents (name, time shown, document), decoded.
fn play(test: &str, docs: Vec<(&str, f64, AnimatedSvg)>) -> Vec<(f64, Image, AnimatedSvg)> {
    let dir: PathBuf =
        std::env::temp_dir().join(format!("cyclik-browser-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut shots = vec![];
    for (name, t, doc) in docs {
        assert!(!doc.svg.contains("<script"), "no script in the animation");
        let svg = dir.join(format!("{test}-{name}.svg"));
        let png = dir.join(format!("{test}-{name}.png"));
        std::fs::write(&svg, &doc.svg).unwrap();
        if let Err(e) = screenshot(&svg, &png, doc.size) {
            panic!("chromium is installed but took no screenshot: {e}");
        }
        shots.push((t, decode(&png), doc));
    }
    let _ = std::fs::remove_dir_all(&dir);
    shots
}

/// Whether Chromium is there to play the animations. Without it the tests
/// skip, saying so, except under `CI=true`, where a missing prerequisite is
/// a failure (.ci/run installs it).
fn chromium_present() -> bool {
    if Path::new(CHROMIUM).exists() {
        return true;
    }
    assert!(
        std::env::var("CI").as_deref() != Ok("true"),
        "CI=true and {CHROMIUM} is not installed: .ci/run installs it (apt-get install chromium)"
    );
    println!("skipped: {CHROMIUM} is not installed (apt-get install chromium)");
    false
}

#[test]
fn chromium_plays_the_arm() {
    if !chromium_present() {
        return;
    }
    let docs = [("early", 0.1), ("late", 0.6)]
        .map(|(name, t)| (name, t, animate(&animation(t)).unwrap()))
        .into();
    let played = play("planar", docs);
    let shots: Vec<(f64, &Image)> = played.iter().map(|(t, img, _)| (*t, img)).collect();
    let docs: Vec<&AnimatedSvg> = played.iter().map(|(_, _, d)| d).collect();
    let doc = &docs[0];
    let blue = (PALETTE[0].0, PALETTE[0].1, PALETTE[0].2);
    let tip = (TIP.0, TIP.1, TIP.2);
    for (i, (t, img)) in shots.iter().enumerate() {
        assert_eq!((img.w as f64, img.h as f64), doc.size, "screenshot size");
        let (_, other) = &shots[1 - i];
        // the arm is where the frame at t puts it, and the other picture differs there
        let arm = arm_at(*t);
        for (a, b) in [(arm[0], arm[1]), (arm[1], arm[2])] {
            let mid = doc.to_px(0, (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1)));
            assert!(
                near(img.at(mid.0, mid.1), blue, 40),
                "t = {t}: the link at {mid:?} is {:?}, not the arm's blue",
                img.at(mid.0, mid.1)
            );
            assert!(
                !near(other.at(mid.0, mid.1), blue, 40),
                "the arm did not move away from {mid:?}"
            );
        }
        // the tip: a disc of the tip colour on the drawn path
        let tip_px = doc.to_px(0, arm[2]);
        assert!(
            near(img.at(tip_px.0, tip_px.1), tip, 40),
            "t = {t}: no tip colour at {tip_px:?}: {:?}",
            img.at(tip_px.0, tip_px.1)
        );
        let path: Vec<(f64, f64)> = (0..=200)
            .map(|k| doc.to_px(0, tip_at(k as f64 / 200.0)))
            .collect();
        let mut on_path = 0;
        // inside the panel (the legend below it has a swatch of the colour)
        let area = doc.panels[0];
        for y in area.y0 as usize..(area.y1 as usize).min(img.h) {
            for x in area.x0 as usize..(area.x1 as usize).min(img.w) {
                let c = img.rgb[y * img.w + x];
                if near(c, tip, 12) {
                    let d = dist_to_polyline((x as f64, y as f64), &path);
                    assert!(
                        d < 8.0,
                        "t = {t}: a tip-colour pixel at ({x}, {y}) is {d:.1} px off the path"
                    );
                    on_path += 1;
                }
            }
        }
        assert!(on_path > 20, "t = {t}: only {on_path} tip-colour pixels");
    }
    // the trace grows: more of the tip colour late than early
    let area = doc.panels[0];
    let count = |img: &Image| {
        let mut n = 0;
        for y in area.y0 as usize..(area.y1 as usize).min(img.h) {
            for x in area.x0 as usize..(area.x1 as usize).min(img.w) {
                n += usize::from(near(img.rgb[y * img.w + x], tip, 12));
            }
        }
        n
    };
    assert!(
        count(shots[1].1) > count(shots[0].1) + 50,
        "the tip's trace does not grow"
    );
}

const SHOULDER: f64 = 0.5;
const UPPER: f64 = 0.6;
const FORE: f64 = 0.5;

/// A tilted circle in space (normal (1, 1, 1)/√3): every view sees an ellipse.
fn tip3_at(t: f64) -> [f64; 3] {
    let a = std::f64::consts::TAU * t;
    let s6 = 6f64.sqrt();
    let u = [1.0 / 2f64.sqrt(), -1.0 / 2f64.sqrt(), 0.0];
    let v = [-1.0 / s6, -1.0 / s6, 2.0 / s6];
    let (c, r) = ([0.55, 0.15, 0.65], 0.22);
    [0, 1, 2].map(|k| c[k] + r * (a.cos() * u[k] + a.sin() * v[k]))
}

/// A column, an upper arm and a forearm: the column fixed on z, the arm
/// turned towards the tip (azimuth) and bent in its vertical plane (elbow up).
fn arm3_at(t: f64) -> Vec<[f64; 3]> {
    let p = tip3_at(t);
    let (az, r, z) = (p[1].atan2(p[0]), p[0].hypot(p[1]), p[2] - SHOULDER);
    let c2 =
        ((r * r + z * z - UPPER * UPPER - FORE * FORE) / (2.0 * UPPER * FORE)).clamp(-1.0, 1.0);
    let q2 = -c2.acos();
    let q1 = z.atan2(r) - (FORE * q2.sin()).atan2(UPPER + FORE * q2.cos());
    let (er, ez) = (UPPER * q1.cos(), SHOULDER + UPPER * q1.sin());
    vec![
        [0.0, 0.0, 0.0],
        [0.0, 0.0, SHOULDER],
        [er * az.cos(), er * az.sin(), ez],
        p,
    ]
}

fn views_animation(start_at: f64) -> ViewsAnimation {
    let times: Vec<f64> = (0..=60).map(|k| k as f64 / 60.0).collect();
    let frames = times.iter().map(|t| arm3_at(*t)).collect();
    let path = (0..=200).map(|k| tip3_at(k as f64 / 200.0)).collect();
    let mut a = ViewsAnimation::new(
        "test arm in space",
        times,
        path,
        vec![SpatialTrack::new("three links", frames, PALETTE[0])],
    );
    a.seconds_per_period = 1e5;
    a.start_at = start_at;
    a
}

#[test]
fn chromium_plays_the_spatial_arm_in_three_views() {
    if !chromium_present() {
        return;
    }
    // the forward kinematics of the test arm hold: the tip is on its circle
    for k in 0..10 {
        let a = arm3_at(k as f64 / 10.0);
        let d = |i: usize, j: usize| {
            (0..3)
                .map(|c| (a[i][c] - a[j][c]).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        assert!((d(1, 2) - UPPER).abs() < 1e-12 && (d(2, 3) - FORE).abs() < 1e-12);
    }
    let docs = [("early", 0.1), ("late", 0.6)]
        .map(|(name, t)| (name, t, animate_views(&views_animation(t)).unwrap()))
        .into();
    let shots = play("views", docs);
    let blue = (PALETTE[0].0, PALETTE[0].1, PALETTE[0].2);
    let tip = (TIP.0, TIP.1, TIP.2);
    for (i, (t, img, doc)) in shots.iter().enumerate() {
        assert_eq!((img.w as f64, img.h as f64), doc.size, "screenshot size");
        let other = &shots[1 - i].1;
        let arm = arm3_at(*t);
        for (v, view) in View::ALL.into_iter().enumerate() {
            let px = |p: [f64; 3]| doc.to_px(v, view.project(p));
            // the moving links (upper arm and forearm) are where the frame
            // puts them, and the other picture differs there
            for (a, b) in [(arm[1], arm[2]), (arm[2], arm[3])] {
                let mid = px([0, 1, 2].map(|k| 0.5 * (a[k] + b[k])));
                assert!(
                    near(img.at(mid.0, mid.1), blue, 40),
                    "t = {t}, {view:?}: the link at {mid:?} is {:?}, not the arm's blue",
                    img.at(mid.0, mid.1)
                );
                assert!(
                    !near(other.at(mid.0, mid.1), blue, 40),
                    "{view:?}: the arm did not move away from {mid:?}"
                );
            }
            let tip_px = px(arm[3]);
            assert!(
                near(img.at(tip_px.0, tip_px.1), tip, 40),
                "t = {t}, {view:?}: no tip colour at {tip_px:?}: {:?}",
                img.at(tip_px.0, tip_px.1)
            );
            // every tip-colour pixel of the view (disc and trace) on the
            // projected path, and enough of them
            let path: Vec<(f64, f64)> = (0..=200).map(|k| px(tip3_at(k as f64 / 200.0))).collect();
            let area = doc.panels[v];
            let mut on_path = 0;
            for y in area.y0 as usize..(area.y1 as usize).min(img.h) {
                for x in area.x0 as usize..(area.x1 as usize).min(img.w) {
                    if near(img.rgb[y * img.w + x], tip, 12) {
                        let d = dist_to_polyline((x as f64, y as f64), &path);
                        assert!(
                            d < 8.0,
                            "t = {t}, {view:?}: a tip-colour pixel at ({x}, {y}) is {d:.1} px off the path"
                        );
                        on_path += 1;
                    }
                }
            }
            assert!(
                on_path > 20,
                "t = {t}, {view:?}: only {on_path} tip-colour pixels"
            );
        }
    }
}
