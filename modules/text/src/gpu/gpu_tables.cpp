// GPU glyph tables on the device: the four tables of docs/DESIGN.md §3 in device-local storage
// buffers, grown by doubling and filled with what the CPU tables (glyph_tables.cpp) gained.
#include <algorithm>
#include <cstdint>

#include "meshtext/renderer.h"

namespace meshtext {

namespace {

constexpr VkBufferUsageFlags kTableUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                           VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                                           VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

// Makes `buffer` hold at least `need` bytes: a new buffer twice as large (or more) filled by a
// GPU copy of the `uploaded` bytes already there. The new buffer is created before anything
// changes, so out of memory (VulkanError) leaves the old one, and all it held, in place.
void growTable(const Context& ctx, Buffer& buffer, size_t uploaded, size_t need, const char* name) {
  if (need <= buffer.size) return;
  Buffer grown = createBuffer(ctx, std::max<VkDeviceSize>({need, buffer.size * 2, 4096}), kTableUsage,
                              MemoryUse::DeviceLocal, name);
  if (buffer.buffer) {
    try {
      // Frames in flight may read the old buffer.
      VK_CHECK_CTX(ctx, ctx.vk.QueueWaitIdle(ctx.queue), std::string("growing ") + name);
      submitOneShot(ctx, [&](VkCommandBuffer cmd) {
        VkBufferCopy copy{0, 0, VkDeviceSize(uploaded)};
        if (copy.size) ctx.vk.CmdCopyBuffer(cmd, buffer.buffer, grown.buffer, 1, &copy);
      });
    } catch (...) {
      destroyBuffer(ctx, grown);
      throw;
    }
    destroyBuffer(ctx, buffer);
  }
  buffer = grown;
}

// Uploads the elements past `uploaded` (bytes) and counts them as uploaded once they are
// there: the one place the typed tables become bytes.
template <class T>
void uploadTail(const Context& ctx, const Buffer& buffer, size_t& uploaded, const std::vector<T>& table) {
  const size_t bytes = table.size() * sizeof(T);
  if (bytes == uploaded) return;
  uploadToBuffer(ctx, buffer, uploaded, reinterpret_cast<const uint8_t*>(table.data()) + uploaded, bytes - uploaded);
  uploaded = bytes;
}

}  // namespace

void syncGlyphTables(const Context& ctx, GpuGlyphTables& g, GlyphTables& t) {
  // Out of memory or device loss part way leaves the GPU tables consistent: all grow
  // first, then the glyph data goes up, and the entries last, since only an entry makes new
  // data reachable. What was not uploaded stays pending for the next call.
  const GlyphTablesSize need = glyphTablesSize(t);
  growTable(ctx, g.entries, g.uploaded.entries, need.entries, "the glyph entry table");
  growTable(ctx, g.glyphlets, g.uploaded.glyphlets, need.glyphlets, "the glyphlet table");
  growTable(ctx, g.vertices, g.uploaded.vertices, need.vertices, "the glyph vertex table");
  growTable(ctx, g.triangles, g.uploaded.triangles, need.triangles, "the glyph triangle table");
  growTable(ctx, g.bands, g.uploaded.bands, need.bands, "the glyph band table");
  growTable(ctx, g.curves, g.uploaded.curves, need.curves, "the glyph curve table");
  uploadTail(ctx, g.glyphlets, g.uploaded.glyphlets, t.glyphlets);
  uploadTail(ctx, g.vertices, g.uploaded.vertices, t.vertices);
  uploadTail(ctx, g.triangles, g.uploaded.triangles, t.triangles);
  uploadTail(ctx, g.bands, g.uploaded.bands, t.bands);
  uploadTail(ctx, g.curves, g.uploaded.curves, t.curves);
  // Entries rewritten in place within what the GPU already has.
  constexpr size_t kEntry = sizeof(gpu::GpuGlyphEntry);
  if (t.dirtyBegin < t.dirtyEnd && t.dirtyBegin * kEntry < g.uploaded.entries) {
    const size_t begin = t.dirtyBegin * kEntry, end = std::min(t.dirtyEnd * kEntry, g.uploaded.entries);
    VK_CHECK_CTX(ctx, ctx.vk.QueueWaitIdle(ctx.queue), "updating glyph entries");  // frames in flight read them
    uploadToBuffer(ctx, g.entries, begin, reinterpret_cast<const uint8_t*>(t.entries.data()) + begin, end - begin);
  }
  t.dirtyBegin = SIZE_MAX;
  t.dirtyEnd = 0;
  uploadTail(ctx, g.entries, g.uploaded.entries, t.entries);
}

void destroyGpuGlyphTables(const Context& ctx, GpuGlyphTables& g) {
  destroyBuffer(ctx, g.entries);
  destroyBuffer(ctx, g.glyphlets);
  destroyBuffer(ctx, g.vertices);
  destroyBuffer(ctx, g.triangles);
  destroyBuffer(ctx, g.bands);
  destroyBuffer(ctx, g.curves);
  g = GpuGlyphTables{};
}

}  // namespace meshtext
