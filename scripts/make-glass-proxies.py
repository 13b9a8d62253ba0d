#!/usr/bin/env python3
"""Writes small stand-ins for Khronos glass samples that are not on this machine, for
`scripts/compare-cycles.py`: each has the one feature of its model that a renderer is most
likely to get wrong, on simple geometry. A benchmark of appearance, never run in CI.

    scripts/make-glass-proxies.py [OUTPUT_FOLDER]     (default: build/glass-proxies)

- iridescent-glass.gltf (IridescentDishWithOlives): a thick-walled glass ball that is a volume
  with KHR_materials_iridescence, over dark olives on a plate.
- blended-shell.gltf (GlassVaseFlowers' left vase): a single-sided, alpha-blended, thick-walled
  shell around a red ball; both of its walls show through each other.
- absorbing-chimney.gltf (GlassHurricaneCandleHolder): a thin-walled glass volume whose
  absorption is strong over its wall's thickness, around an opaque candle.

The geometry and the glTF writer are those of scripts/make-scenes.py.
"""

import importlib.util
import sys
from pathlib import Path

HERE = Path(__file__).parent
spec = importlib.util.spec_from_file_location("make_scenes", HERE / "make-scenes.py")
ms = importlib.util.module_from_spec(spec)
spec.loader.exec_module(ms)


def inside_out(mesh):
    """The mesh facing the other way: normals negated, each triangle wound backwards."""
    flipped = [i for t in range(0, len(mesh.indices), 3)
               for i in (mesh.indices[t], mesh.indices[t + 2], mesh.indices[t + 1])]
    return ms.Mesh(mesh.positions, [ms.scale(n, -1.0) for n in mesh.normals], mesh.uvs, flipped)


def shell(outer, inner, segments=64, rings=32):
    """A closed thick-walled ball: the outer sphere facing out, the inner one facing in, so the
    wall between them is the volume."""
    return ms.merge(ms.uv_sphere(outer, segments, rings),
                    inside_out(ms.uv_sphere(inner, segments, rings)))


def glass(g, name, **volume):
    return g.layered_material(name, (1, 1, 1), 0.0, 0.0, transmission={"transmissionFactor": 1.0},
                              volume={"thicknessFactor": 0.1, **volume})


def scene_with(g, name, nodes, eye, target):
    nodes.append(g.node("floor", mesh=g.mesh("floor", (
        g.geometry(ms.rect((0, 0, 0), ms.Y, (0, 0, -1), 8, 8)), g.material("grey", (0.5,) * 3)))))
    nodes.append(g.node("camera", eye, ms.look_at(eye, target),
                        camera=g.perspective("camera", 0.6, 1.0)))
    g.scene(name, nodes)
    return g


def iridescent_glass():
    g = ms.Gltf("glint's stand-in for IridescentDishWithOlives: iridescent volume glass")
    cover = glass(g, "iridescent-glass")
    g.doc["materials"][cover]["extensions"]["KHR_materials_iridescence"] = {
        "iridescenceFactor": 1.0, "iridescenceThicknessMinimum": 500.0,
        "iridescenceThicknessMaximum": 550.0}
    g.use("KHR_materials_iridescence")
    olive = g.material("olive", (0.12, 0.16, 0.04))
    ball = g.geometry(ms.uv_sphere(1.0, 32, 16))
    nodes = [g.node("cover", (0, 0.9, 0), mesh=g.mesh("cover", (g.geometry(shell(0.8, 0.74)),
                                                                 cover)))]
    for k, (x, z) in enumerate([(-0.25, 0.1), (0.2, 0.2), (0.0, -0.25)]):
        nodes.append(g.node(f"olive-{k}", (x, 0.35, z), scaling=(0.2,) * 3,
                            mesh=g.mesh(f"olive-{k}", (ball, olive))))
    plate = ms.box((1.8, 0.15, 1.8))
    nodes.append(g.node("plate", (0, 0.075, 0), mesh=g.mesh("plate", (
        g.geometry(plate), g.material("plate", (0.3, 0.3, 0.35))))))
    return scene_with(g, "IridescentGlass", nodes, (0, 2.2, 3.2), (0, 0.7, 0))


def blended_shell():
    g = ms.Gltf("glint's stand-in for GlassVaseFlowers' blended vase: a single-sided blended shell")
    blend = g.layered_material("glass-alpha", (0.15, 0.15, 0.15), 0.0, 0.0)
    g.doc["materials"][blend]["pbrMetallicRoughness"]["baseColorFactor"][3] = 0.3
    g.doc["materials"][blend]["alphaMode"] = "BLEND"
    del g.doc["materials"][blend]["extensions"]
    nodes = [g.node("vase", (0, 0.9, 0), mesh=g.mesh("vase", (g.geometry(shell(0.8, 0.72)),
                                                               blend))),
             g.node("ball", (0, 0.9, 0), scaling=(0.35,) * 3, mesh=g.mesh("ball", (
                 g.geometry(ms.uv_sphere(1.0, 32, 16)), g.material("red", (0.8, 0.1, 0.08)))))]
    return scene_with(g, "BlendedShell", nodes, (0, 1.6, 3.2), (0, 0.8, 0))


def absorbing_chimney():
    g = ms.Gltf("glint's stand-in for GlassHurricaneCandleHolder: strong absorption in a thin "
                "glass wall")
    chimney = glass(g, "absorbing-glass", attenuationColor=[0.8, 0.95, 1.0],
                    attenuationDistance=0.02)
    nodes = [g.node("chimney", (0, 0.9, 0), scaling=(1.0, 1.3, 1.0),
                    mesh=g.mesh("chimney", (g.geometry(shell(0.8, 0.77)), chimney))),
             g.node("candle", (0, 0.5, 0), mesh=g.mesh("candle", (
                 g.geometry(ms.box((0.4, 1.0, 0.4))), g.material("wax", (0.9, 0.85, 0.7)))))]
    return scene_with(g, "AbsorbingChimney", nodes, (0, 1.8, 3.6), (0, 0.9, 0))


def main():
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE.parent / "build" / "glass-proxies"
    folder.mkdir(parents=True, exist_ok=True)
    for name, build in {"iridescent-glass.gltf": iridescent_glass,
                        "blended-shell.gltf": blended_shell,
                        "absorbing-chimney.gltf": absorbing_chimney}.items():
        scene = build()
        (folder / name).write_text(scene.json_text(), encoding="utf-8")
        print(f"{folder / name}: {scene.triangle_count} triangles")


if __name__ == "__main__":
    main()
