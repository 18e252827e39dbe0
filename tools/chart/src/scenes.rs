//! The scene programs, the configurations the chart renders, and the methods it compares.

use crate::params as p;
use crate::truth::{Scene, Shape};

/// One C program of `scenes/`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Program {
    SphereGlu,
    SphereGlut,
    Plane,
    EightLights,
}

impl Program {
    pub const ALL: [Program; 4] = [
        Program::SphereGlu,
        Program::SphereGlut,
        Program::Plane,
        Program::EightLights,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Program::SphereGlu => "sphere_glu",
            Program::SphereGlut => "sphere_glut",
            Program::Plane => "plane",
            Program::EightLights => "eight_lights",
        }
    }

    /// A GLUT program: headless under gl_lite, freeglut on an X server (Xvfb) under Mesa.
    pub fn is_glut(self) -> bool {
        self == Program::SphereGlut
    }

    /// Mesa's build needs libGLU (gl_lite provides GLU itself).
    pub fn needs_glu(self) -> bool {
        matches!(self, Program::SphereGlu | Program::EightLights)
    }

    /// The analytic scene the program draws (the slice count does not matter to the truth).
    pub fn truth(self) -> Scene {
        match self {
            Program::SphereGlu | Program::SphereGlut => Scene::from_layouts(
                (
                    p::SPH_GEOM[0],
                    p::SPH_GEOM[1],
                    Shape::Sphere {
                        radius: p::SPH_GEOM[2],
                    },
                ),
                &p::SPH_LIGHTS,
                &p::SPH_MATERIAL,
                &p::SPH_MODEL,
            ),
            Program::Plane => Scene::from_layouts(
                (
                    p::PLN_GEOM[0],
                    p::PLN_GEOM[1],
                    Shape::Plane {
                        half: p::PLN_GEOM[2],
                    },
                ),
                &p::PLN_LIGHTS,
                &p::PLN_MATERIAL,
                &p::PLN_MODEL,
            ),
            Program::EightLights => Scene::from_layouts(
                (
                    p::EGT_GEOM[0],
                    p::EGT_GEOM[1],
                    Shape::Sphere {
                        radius: p::EGT_GEOM[2],
                    },
                ),
                &p::EGT_LIGHTS,
                &p::EGT_MATERIAL,
                &p::EGT_MODEL,
            ),
        }
    }
}

/// One rendered configuration: a program with a slice count.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Config {
    /// Scene name in the CSV: `sphere`, `plane`, `eight_lights`, `sweep_gluSphere`,
    /// `sweep_glutSolidSphere`.
    pub scene: &'static str,
    pub program: Program,
    /// The SLICES argument, for the programs that take one.
    pub slices: Option<u32>,
}

impl Config {
    /// File stem of this configuration's binaries' outputs.
    pub fn stem(&self) -> String {
        match self.slices {
            Some(s) => format!("{}_{s}", self.scene),
            None => self.scene.to_string(),
        }
    }
}

/// The fixed scenes (a), (b), (c), then the tessellation sweep of both sphere programs.
pub fn configs(sweep: &[u32]) -> Vec<Config> {
    let mut v = vec![
        Config {
            scene: "sphere",
            program: Program::SphereGlu,
            slices: Some(p::SPH_SLICES[0] as u32),
        },
        Config {
            scene: "plane",
            program: Program::Plane,
            slices: None,
        },
        Config {
            scene: "eight_lights",
            program: Program::EightLights,
            slices: None,
        },
    ];
    for (scene, program) in [
        ("sweep_gluSphere", Program::SphereGlu),
        ("sweep_glutSolidSphere", Program::SphereGlut),
    ] {
        for &s in sweep {
            v.push(Config {
                scene,
                program,
                slices: Some(s),
            });
        }
    }
    v
}

/// A way of rendering: one of gl_lite's `GL_LITE_LIGHTING` methods, or a Mesa driver.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Method {
    General,
    Compiled,
    Approx,
    PerPixel,
    Llvmpipe,
    Softpipe,
}

impl Method {
    pub const ALL: [Method; 6] = [
        Method::General,
        Method::Compiled,
        Method::Approx,
        Method::PerPixel,
        Method::Llvmpipe,
        Method::Softpipe,
    ];

    /// The CSV name: the `GL_LITE_LIGHTING` value, or the Gallium driver.
    pub fn name(self) -> &'static str {
        match self {
            Method::General => "general",
            Method::Compiled => "compiled",
            Method::Approx => "approx",
            Method::PerPixel => "perpixel",
            Method::Llvmpipe => "llvmpipe",
            Method::Softpipe => "softpipe",
        }
    }

    /// The chart's legend text.
    pub fn label(self) -> &'static str {
        match self {
            Method::General => "gl_lite general (1, exact per-vertex)",
            Method::Compiled => "gl_lite compiled (2, default)",
            Method::Approx => "gl_lite approx (3, opt-in)",
            Method::PerPixel => "gl_lite perpixel (4, opt-in)",
            Method::Llvmpipe => "Mesa llvmpipe (reference)",
            Method::Softpipe => "Mesa softpipe",
        }
    }

    pub fn is_mesa(self) -> bool {
        matches!(self, Method::Llvmpipe | Method::Softpipe)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn configs_cover_scenes_and_sweep() {
        let c = configs(&[8, 64]);
        let names: Vec<String> = c.iter().map(Config::stem).collect();
        assert_eq!(
            names,
            [
                "sphere_16",
                "plane",
                "eight_lights",
                "sweep_gluSphere_8",
                "sweep_gluSphere_64",
                "sweep_glutSolidSphere_8",
                "sweep_glutSolidSphere_64"
            ]
        );
        assert_eq!(Program::Plane.truth().lights.len(), 2);
        assert_eq!(Program::EightLights.truth().lights.len(), 8);
        assert!(Program::EightLights.truth().separate_specular);
    }
}
