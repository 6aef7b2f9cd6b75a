#pragma once
// Writes a deposition's result as packing.h5 (layout: dem/io/packing_schema.hpp, docs/formats.md) plus the XDMF
// sidecar for ParaView.
#include <filesystem>

#include "dem/io/provenance.hpp"
#include "dem/scene/deposition.hpp"

namespace adem::scene {

// Both files are written atomically; the XDMF refers to the HDF5 file by its name (same folder).
void write_packing(const std::filesystem::path& h5, const Deposition& run, const io::Provenance& prov);

}  // namespace adem::scene
