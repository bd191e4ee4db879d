//! `deb [--out DIR]`: Debian packages of softgl, built with the system's `dpkg-deb`, that
//! install beside Mesa's packages without clashing with any of them: `softgl` puts the
//! libraries in `/usr/lib/<triplet>/softgl/` (with their pkg-config files, off
//! pkg-config's default path) and the headers in `/usr/include/softgl/GL/`, so nothing
//! of Mesa's (`libgl1`, `libosmesa6`, `mesa-common-dev`, ...) is replaced or shadowed;
//! programs use softgl through `softgl-run`, or are built against it with
//! `PKG_CONFIG_PATH=/usr/lib/<triplet>/softgl/pkgconfig`. The one file outside that
//! folder is the link `/usr/lib/<triplet>/libGLX_softgl.so.0` to the GLX vendor library,
//! where libglvnd's libGLX finds it by name (`__GLX_VENDOR_LIBRARY_NAME=softgl`), beside
//! Mesa's `libGLX_mesa.so.0`. `softgl-dbgsym` holds the
//! libraries' debug info, kept apart as distributions do.

use crate::install::{install, Layout};
use std::path::{Path, PathBuf};
use std::process::Command;

const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The host's Debian architecture and multiarch triplet (amd64, x86_64-linux-gnu).
fn architecture() -> Result<(String, String), String> {
    let query = |variable: &str| -> Result<String, String> {
        let out = Command::new("dpkg-architecture")
            .args(["-q", variable])
            .output()
            .map_err(|e| format!("dpkg-architecture: {e} (apt-get install dpkg-dev)"))?;
        Ok(String::from_utf8_lossy(&out.stdout).trim().to_string())
    };
    Ok((query("DEB_HOST_ARCH")?, query("DEB_HOST_MULTIARCH")?))
}

/// Builds `softgl_<version>_<arch>.deb` and `softgl-dbgsym_...deb` in `out` from the
/// libraries in `lib`; returns their paths.
pub fn build(root: &Path, lib: &Path, out: &Path) -> Result<Vec<PathBuf>, String> {
    let (arch, triplet) = architecture()?;
    let work = tempfile::tempdir().map_err(|e| e.to_string())?;
    let (main, dbgsym) = (work.path().join("softgl"), work.path().join("dbgsym"));
    let libdir = format!("/usr/lib/{triplet}/softgl");
    let layout = Layout::parse(
        &[
            "--prefix",
            "/usr",
            "--libdir",
            &libdir,
            "--includedir",
            "/usr/include/softgl",
            // libGLX finds its vendors by name on the loader path: a link beside
            // glvnd's own (libGLX_mesa.so.0), a name no other package uses.
            "--glvnd-libdir",
            &format!("/usr/lib/{triplet}"),
            "--destdir",
            &main.display().to_string(),
        ]
        .map(String::from),
    )?;
    install(root, lib, &layout)?;
    // dpkg keeps the list of installed files; the install's own list and the
    // uninstall it serves are not the package's.
    let _ = std::fs::remove_dir_all(main.join("usr/share/softgl"));
    // The debug info goes to its own package, at the same place.
    let debug = format!("{libdir}/.debug");
    let debug_to = dbgsym.join(debug.trim_start_matches('/'));
    std::fs::create_dir_all(debug_to.parent().expect("a folder")).map_err(|e| e.to_string())?;
    std::fs::rename(main.join(debug.trim_start_matches('/')), &debug_to)
        .map_err(|e| format!("{}: {e}", debug_to.display()))?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let description = format!(
        "fixed-function OpenGL 1.x and OSMesa in software\n \
         softgl's libGL.so.1 and libOSMesa.so.8 in {libdir}, beside Mesa's\n \
         (not replacing them). Run a program on them with softgl-run PROGRAM, or\n \
         build against them with PKG_CONFIG_PATH={libdir}/pkgconfig. Programs\n \
         linked with libglvnd run on softgl's vendor libraries with\n \
         __GLX_VENDOR_LIBRARY_NAME=softgl (GLX: libGLX_softgl.so.0) and\n \
         __EGL_VENDOR_LIBRARY_FILENAMES={libdir}/softgl_egl.json (EGL), or\n \
         softgl-run --glvnd PROGRAM."
    );
    let mut built = Vec::new();
    for (root, package, extra, description) in [
        (&main, "softgl", "Depends: libc6\nSection: libs\n", description.as_str()),
        (
            &dbgsym,
            "softgl-dbgsym",
            &*format!("Depends: softgl (= {VERSION})\nSection: debug\n"),
            "debug info of softgl's libraries\n The DWARF of libGL.so.1 and libOSMesa.so.8, which GDB finds by their\n .gnu_debuglink.",
        ),
    ] {
        let control = root.join("DEBIAN/control");
        std::fs::create_dir_all(control.parent().expect("a folder")).map_err(|e| e.to_string())?;
        std::fs::write(
            &control,
            format!(
                "Package: {package}\nVersion: {VERSION}\nArchitecture: {arch}\n\
                 Maintainer: the softgl authors <softgl@localhost>\n{extra}\
                 Priority: optional\nDescription: {description}\n"
            ),
        )
        .map_err(|e| e.to_string())?;
        let deb = out.join(format!("{package}_{VERSION}_{arch}.deb"));
        crate::run(
            Command::new("dpkg-deb")
                .args(["--root-owner-group", "--build"])
                .arg(root)
                .arg(&deb),
        )?;
        built.push(deb);
    }
    Ok(built)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The files of a package (`dpkg-deb -c`), as absolute paths.
    fn contents(deb: &Path) -> Vec<String> {
        let out = Command::new("dpkg-deb")
            .arg("-c")
            .arg(deb)
            .output()
            .unwrap();
        assert!(out.status.success(), "{out:?}");
        String::from_utf8_lossy(&out.stdout)
            .lines()
            .filter(|l| !l.starts_with('d'))
            .filter_map(|l| l.split_whitespace().nth(5))
            .map(|p| p.trim_start_matches('.').to_string())
            .collect()
    }

    /// The packages build, hold what softgl installs, and none of their files is one an
    /// installed package (Mesa's among them) owns.
    #[test]
    fn packages_install_beside_mesa() {
        let (root, lib) = crate::tests::built_libraries();
        let out = tempfile::tempdir().unwrap();
        let debs = build(&root, &lib, out.path()).expect("the packages build");
        let (_, triplet) = architecture().unwrap();
        let files = contents(&debs[0]);
        for wanted in [
            format!("/usr/lib/{triplet}/softgl/libOSMesa.so.8"),
            format!("/usr/lib/{triplet}/softgl/libGL.so.1"),
            format!("/usr/lib/{triplet}/softgl/libEGL_softgl.so.0"),
            format!("/usr/lib/{triplet}/softgl/softgl_egl.json"),
            format!("/usr/lib/{triplet}/softgl/libGLX_softgl.so.0"),
            format!("/usr/lib/{triplet}/libGLX_softgl.so.0"),
            format!("/usr/lib/{triplet}/softgl/pkgconfig/osmesa.pc"),
            "/usr/include/softgl/GL/gl.h".to_string(),
            "/usr/bin/softgl-run".to_string(),
        ] {
            assert!(files.contains(&wanted), "{wanted} in {files:?}");
        }
        assert!(
            contents(&debs[1])
                .iter()
                .all(|f| f.contains("/softgl/.debug/")),
            "the debug package holds the debug info only"
        );
        for file in files.iter().chain(&contents(&debs[1])) {
            let owner = Command::new("dpkg").args(["-S", file]).output().unwrap();
            assert!(
                !owner.status.success(),
                "{file} is already owned: {}",
                String::from_utf8_lossy(&owner.stdout)
            );
        }
    }
}
