#pragma once
// Mesh files, chosen by extension (Open3D-style table): read .ply .obj .stl
// .off (by palpate's own strict readers); write .ply (binary) .obj .stl
// (binary) through assimp.

#include <filesystem>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::core {

/// Reads a triangle mesh; polygons are triangulated and duplicate vertices joined.
/// Throws InputError naming the file (and the line or element) for a missing,
/// unreadable, malformed or empty mesh, a non-finite vertex, an index out of
/// range or an unsupported extension.
[[nodiscard]] TriangleMesh read_mesh(const std::filesystem::path& path);

/// Throws the InputError write_mesh would throw for `path`'s extension, so that
/// a long computation can reject an output path before it starts.
void check_mesh_output_path(const std::filesystem::path& path);

/// Writes atomically. Throws InputError for an unsupported extension or a
/// mesh that find_mesh_defect rejects.
void write_mesh(const TriangleMesh& mesh, const std::filesystem::path& path);

}  // namespace palpate::core
