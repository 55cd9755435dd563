//! Writes an arm family as robot files:
//!
//!   cargo run -p arm-families -- --family tuning|validation --out DIR [--payload KG] [--limit K]
//!   cargo run -p arm-families -- --planar-family tuning|validation --out DIR [--limit K]
//!
//! `DIR/<ID>.toml` and `DIR/<ID>.urdf` per arm (the family's declaration in
//! arm-families/families.toml; `--limit K`: its first K arms only), each
//! accepted by `cargo xtask bundle --robot DIR/<ID>.toml --name <ID>`.
//! Prints one line per arm: the robot file, the joint count and the drives.
//! The planar families write `DIR/<ID>.toml` per chain (no URDF).

use arm_families::{Family, PlanarFamily};
use std::path::PathBuf;

fn run(args: &[String]) -> Result<(), String> {
    let (mut family, mut out, mut payload, mut limit) = (None, None, 0.0, None);
    let mut planar = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || it.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "--family" => family = Some(Family::parse(value()?)?),
            "--planar-family" => planar = Some(PlanarFamily::parse(value()?)?),
            "--out" => out = Some(PathBuf::from(value()?)),
            "--payload" => {
                let v = value()?;
                payload = v
                    .parse::<f64>()
                    .ok()
                    .filter(|p| p.is_finite() && *p >= 0.0)
                    .ok_or(format!("--payload {v}: a mass in kg, >= 0"))?;
            }
            "--limit" => {
                let v = value()?;
                limit = Some(
                    v.parse::<usize>()
                        .map_err(|_| format!("--limit {v}: a count"))?,
                );
            }
            other => return Err(format!("unknown argument {other}")),
        }
    }
    let out = out.ok_or("--out DIR is required")?;
    if let Some(planar) = planar {
        if family.is_some() || payload != 0.0 {
            return Err("--planar-family takes neither --family nor --payload".into());
        }
        let chains = planar.chains();
        for chain in chains.iter().take(limit.unwrap_or(chains.len())) {
            chain.check()?;
            println!("{} {}", chain.write(&out)?.display(), chain.n);
        }
        return Ok(());
    }
    let family = family.ok_or("--family tuning|validation is required")?;
    let arms = family.arms(payload);
    let take = limit.unwrap_or(arms.len());
    for arm in arms.iter().take(take) {
        arm.check()?;
        let path = arm.write(&out)?;
        let drives: Vec<&str> = arm.drives.iter().map(|d| d.name).collect();
        println!("{} {} {}", path.display(), arm.n, drives.join(","));
    }
    Ok(())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let Err(e) = run(&args) {
        eprintln!(
            "arm-families: {e}\nusage: arm-families --family tuning|validation --out DIR [--payload KG] [--limit K]\n       arm-families --planar-family tuning|validation --out DIR [--limit K]"
        );
        std::process::exit(2);
    }
}
