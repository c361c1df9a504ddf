#pragma once
// Mesh files through assimp, chosen by extension (Open3D-style table):
// read .ply .obj .stl .off; write .ply (binary) .obj .stl (binary).

#include <filesystem>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::core {

/// Reads a triangle mesh; polygons are triangulated and duplicate vertices joined.
/// Throws InputError naming the file for a missing, unreadable or empty mesh or
/// an unsupported extension.
[[nodiscard]] TriangleMesh read_mesh(const std::filesystem::path& path);

/// Throws the InputError write_mesh would throw for `path`'s extension, so that
/// a long computation can reject an output path before it starts.
void check_mesh_output_path(const std::filesystem::path& path);

/// Writes atomically. Throws InputError for an unsupported extension or a
/// mesh that find_mesh_defect rejects.
void write_mesh(const TriangleMesh& mesh, const std::filesystem::path& path);

}  // namespace palpate::core
