#!/usr/bin/env python3
"""Writes the texture-extension fixtures of tests/scene/gltf_textures_test.cpp into
tests/data/gltf/: EXT_texture_webp, EXT_texture_avif and KHR_texture_basisu textures, with and
without a fallback source, whole and corrupt.

Each is the quad of make_fixtures.py (whose helpers it uses) with one base-colour texture of
2x2 texels the tests know. The output is checked in; run this only to regenerate it. It needs
cwebp (Debian's webp) and oiiotool (openimageio-tools):

    python3 tests/data/make_texture_fixtures.py
"""

import base64
import os
import subprocess
import tempfile

import make_fixtures as mf

# The texels of the extension images and of the PNG fallbacks (row 0 on top), all different so
# that a test can tell which image was used. SEMI has alpha 0.5, 0.25 and 0 with colours that
# premultiplying in 8 bits would change (200 * 128 / 255 = 100.4).
EXT_TEXELS = [[(200, 100, 50, 255), (10, 250, 90, 255)], [(0, 0, 255, 255), (255, 255, 255, 255)]]
PNG_TEXELS = [[(0, 128, 0, 255)] * 2] * 2
SEMI_TEXELS = [[(200, 100, 50, 128), (10, 250, 90, 64)], [(30, 60, 90, 0), (255, 255, 255, 255)]]
# AVIF stores colour at half resolution (4:2:0), so its texels differ in grey only.
GREY_TEXELS = [[(200, 200, 200, 128), (50, 50, 50, 64)], [(100, 100, 100, 0), (255, 255, 255, 255)]]

# The 12-byte KTX2 identifier and a few bytes: never decoded, only recognised.
KTX2 = b"\xabKTX 20\xbb\r\n\x1a\n" + bytes(20)


def png_bytes(texels):
    return mf.png_bytes(2, 2, texels)


def encoded(texels, kind):
    """Lossless WebP (cwebp -exact keeps the colour under alpha 0), or AVIF at quality 100
    (lossy: 4:2:0 chroma; libheif keeps alpha straight)."""
    with tempfile.TemporaryDirectory() as tmp:
        src, out = os.path.join(tmp, "in.png"), os.path.join(tmp, "out." + kind)
        with open(src, "wb") as f:
            f.write(png_bytes(texels))
        if kind == "webp":
            subprocess.run(["cwebp", "-quiet", "-lossless", "-exact", src, "-o", out], check=True)
        else:
            # Read unassociated: oiiotool would otherwise write premultiplied colour to AVIF.
            subprocess.run(["oiiotool", "--iconfig", "oiio:UnassociatedAlpha", "1", src,
                            "--attrib", "compression", "avif:100", "-o", out], check=True)
        with open(out, "rb") as f:
            return f.read()


def textured_quad(images, texture, extensions_used, required=()):
    """The quad with material 0 'textured' whose base colour is texture 0."""
    g = mf.quad_document(with_uv=True)
    g.doc["extensionsUsed"] = list(extensions_used)
    if required:
        g.doc["extensionsRequired"] = list(required)
    g.doc["images"] = images
    g.doc["textures"] = [texture]
    g.doc["materials"] = [{"name": "textured",
                           "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    g.doc["meshes"][0]["primitives"][0]["material"] = 0
    return g


def main():
    webp, semi = encoded(EXT_TEXELS, "webp"), encoded(SEMI_TEXELS, "webp")
    avif = encoded(GREY_TEXELS, "avif")
    fallback = png_bytes(PNG_TEXELS)
    for name, data in [("tex_2x2.webp", webp), ("tex_semi_2x2.webp", semi),
                       ("tex_grey_2x2.avif", avif), ("tex_semi_2x2.png", png_bytes(SEMI_TEXELS)),
                       ("tex_fallback_2x2.png", fallback), ("tex_2x2.ktx2", KTX2)]:
        mf.write_bytes(name, data)
    # Corrupt: a WebP whose header is whole and whose pixel data is cut after 30 bytes.
    mf.write_bytes(mf.bad("corrupt.webp"), webp[:30] + bytes(8))
    mf.write_bytes(mf.bad("tex_fallback_2x2.png"), fallback)

    webp_ext = "EXT_texture_webp"
    only_webp = {"extensions": {webp_ext: {"source": 0}}}
    with_fallback = {"source": 1, "extensions": {webp_ext: {"source": 0}}}
    ext_and_png = [{"uri": "tex_2x2.webp"}, {"uri": "tex_fallback_2x2.png"}]
    # WebP only, which the file requires; WebP with a PNG fallback; semi-transparent WebP.
    textured_quad([{"uri": "tex_2x2.webp"}], only_webp, [webp_ext], [webp_ext]).write_datauri(
        "tex_webp.gltf")
    textured_quad(ext_and_png, with_fallback, [webp_ext]).write_datauri("tex_webp_fallback.gltf")
    textured_quad([{"uri": "tex_semi_2x2.webp"}], only_webp, [webp_ext]).write_datauri(
        "tex_webp_alpha.gltf")
    # A corrupt WebP, with and without the PNG fallback.
    bad_webp = [{"uri": "corrupt.webp"}, {"uri": "tex_fallback_2x2.png"}]
    textured_quad(bad_webp, with_fallback, [webp_ext]).write_datauri(
        mf.bad("warn_corrupt_webp_fallback.gltf"))
    textured_quad(bad_webp[:1], only_webp, [webp_ext]).write_datauri(
        mf.bad("warn_corrupt_webp.gltf"))

    # AVIF from a file beside the glTF, and embedded in a GLB's binary chunk.
    avif_ext = "EXT_texture_avif"
    only_avif = {"extensions": {avif_ext: {"source": 0}}}
    textured_quad([{"uri": "tex_grey_2x2.avif"}], only_avif, [avif_ext]).write_datauri(
        "tex_avif.gltf")
    g = textured_quad([], only_avif, [avif_ext], [avif_ext])
    g.doc["images"] = [{"bufferView": g.view(avif), "mimeType": "image/avif"}]
    g.write_glb("tex_avif.glb")
    # The same GLB with the image's bufferView starting past its buffer's end (found by the
    # fuzzer: tinygltf 2.8 hands image bytes to the loader without checking this).
    g = textured_quad([], only_avif, [avif_ext], [avif_ext])
    view = g.view(avif)
    g.doc["images"] = [{"bufferView": view, "mimeType": "image/avif"}]
    js, bn = g.glb_chunks()
    g.doc["bufferViews"][view]["byteOffset"] = len(bn) - 16
    mf.write_bytes(mf.bad("image_view_past_buffer.glb"), mf.glb(*g.glb_chunks()))
    # The same AVIF as a data URI, in a .gltf.
    g = textured_quad([{"uri": "data:image/avif;base64," + base64.b64encode(avif).decode()}],
                      only_avif, [avif_ext])
    g.write_datauri("tex_avif_datauri.gltf")

    # KTX2 with a PNG fallback; required without one; used, not required, without one.
    basisu = "KHR_texture_basisu"
    ktx_and_png = [{"uri": "tex_2x2.ktx2", "mimeType": "image/ktx2"},
                   {"uri": "tex_fallback_2x2.png"}]
    textured_quad(ktx_and_png, {"source": 1, "extensions": {basisu: {"source": 0}}},
                  [basisu]).write_datauri("tex_basisu_fallback.gltf")
    mf.write_bytes(mf.bad("tex_2x2.ktx2"), KTX2)
    only_ktx = {"extensions": {basisu: {"source": 0}}}
    textured_quad(ktx_and_png[:1], only_ktx, [basisu], [basisu]).write_datauri(
        mf.bad("basisu_required_no_fallback.gltf"))
    textured_quad(ktx_and_png[:1], only_ktx, [basisu]).write_datauri(
        mf.bad("warn_basisu_no_fallback.gltf"))


if __name__ == "__main__":
    main()
