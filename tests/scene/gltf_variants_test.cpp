// KHR_materials_variants (src/scene/gltf_variants.cpp) on variants.gltf: see variants_document()
// in tests/data/make_fixtures.py for which primitive maps which variant to which material.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "scene/gltf_test_helpers.h"

namespace glint {
namespace {

LoadOptions variant(const std::string& choice) {
    LoadOptions o;
    o.variant = choice;
    return o;
}

/// The material of each of the two triangles (one per primitive); 3 is the default material.
std::vector<uint32_t> materials_of(const LoadOptions& options) {
    return load("variants.gltf", options).triangle_materials;
}

TEST(GltfVariants, WithoutAVariantEachPrimitiveKeepsItsOwnMaterial) {
    const Scene s = load("variants.gltf");
    expect_consistent(s);
    EXPECT_TRUE(s.warnings.empty());
    EXPECT_EQ(s.variants, (std::vector<std::string>{"red", "blue", ""}));
    EXPECT_EQ(s.triangle_materials, (std::vector<uint32_t>{0, 3}));
}

TEST(GltfVariants, AVariantByNameOrIndexSwapsTheMappedMaterials) {
    EXPECT_EQ(materials_of(variant("red")), (std::vector<uint32_t>{1, 3}));
    EXPECT_EQ(materials_of(variant("0")), (std::vector<uint32_t>{1, 3}));
    // The first mapping that lists the variant wins.
    EXPECT_EQ(materials_of(variant("blue")), (std::vector<uint32_t>{2, 2}));
    EXPECT_EQ(materials_of(variant("2")), (std::vector<uint32_t>{2, 3}));  // Unnamed.
}

// An input error (exit 1), as an unknown camera or animation is.
TEST(GltfVariants, AVariantThatDoesNotExistIsAnErrorListingThoseThatDo) {
    const std::string known = "(the file has variant 0 'red', variant 1 'blue', variant 2)";
    for (const std::string choice : {"green", "3", "-1"}) {
        SCOPED_TRACE(choice);
        try {
            load("variants.gltf", variant(choice));
            ADD_FAILURE() << "no exception";
        } catch (const UsageError&) {
            ADD_FAILURE() << "a usage error";
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()), fixture("variants.gltf").string() + ": variant '" +
                                                 choice + "' does not exist " + known);
        }
    }
    expect_load_error("triangle_datauri.gltf",
                      "variant 'red' does not exist (the file has no variants)", variant("red"));
}

TEST(GltfBadInput, VariantMappingsToWhatDoesNotExist) {
    // Refused whether or not a variant is chosen: the file is broken either way.
    for (const LoadOptions& o : {LoadOptions{}, variant("blue")}) {
        expect_load_error("bad/variant_material_missing.gltf",
                          "mesh 0 primitive 1: KHR_materials_variants mapping 1: material 5 does "
                          "not exist",
                          o);
        expect_load_error("bad/variant_index_missing.gltf",
                          "mesh 0 primitive 0: KHR_materials_variants mapping 0: variant 3 does "
                          "not exist (the file has 3 variants)",
                          o);
    }
}

}  // namespace
}  // namespace glint
