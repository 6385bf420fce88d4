//! The animation played by a real browser: headless Chromium takes
//! screenshots at two times, and the pictures must show the arm in two places
//! and the tip on the path it traces.
//!
//! The times are chosen without script: the test writes the SVG with one
//! period lasting 10⁵ s and the animations begun `start_at` periods in the
//! past, so the frame at `start_at` is on screen at load and stays there (to
//! 10⁻⁵ of a period per second) while Chromium takes its picture.
//!
//! Skipped (passing, with the reason printed) where /usr/bin/chromium is absent.

use cyclik_figures::{Animation, ArmTrack, PALETTE, TIP, animate};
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

#[test]
fn chromium_plays_the_arm() {
    if !Path::new(CHROMIUM).exists() {
        println!("skipped: {CHROMIUM} is not installed (apt-get install chromium)");
        return;
    }
    let dir: PathBuf =
        std::env::temp_dir().join(format!("cyclik-browser-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut shots = vec![];
    let mut docs = vec![];
    for (name, t) in [("early", 0.1), ("late", 0.6)] {
        let doc = animate(&animation(t)).unwrap();
        assert!(!doc.svg.contains("<script"), "no script in the animation");
        let svg = dir.join(format!("{name}.svg"));
        let png = dir.join(format!("{name}.png"));
        std::fs::write(&svg, &doc.svg).unwrap();
        if let Err(e) = screenshot(&svg, &png, doc.size) {
            panic!("chromium is installed but took no screenshot: {e}");
        }
        shots.push((t, decode(&png)));
        docs.push(doc);
    }
    let _ = std::fs::remove_dir_all(&dir);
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
        count(&shots[1].1) > count(&shots[0].1) + 50,
        "the tip's trace does not grow"
    );
}
