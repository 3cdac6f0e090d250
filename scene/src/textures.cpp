// Sampled textures: one image uploaded once, a sampler and a plain descriptor set (no
// descriptor indexing, so it runs on every Vulkan 1.3 device). Used by the coverage-atlas
// text path of meshtext-bench (tools/bench/atlas_text.cpp).
#include <cstring>

#include "meshtext/textures.h"

namespace meshtext {

Texture createTexture(const Context& ctx, uint32_t width, uint32_t height, VkFormat format, const void* pixels,
                      VkDeviceSize bytes, VkShaderStageFlags stages) {
  const VulkanFunctions& vk = ctx.vk;
  Texture t;
  t.image = createImage(ctx, width, height, format, VK_SAMPLE_COUNT_1_BIT,
                        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_IMAGE_ASPECT_COLOR_BIT);

  Buffer staging = createBuffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
  std::memcpy(staging.mapped, pixels, bytes);
  flushBuffer(ctx, staging, 0, VK_WHOLE_SIZE);
  submitOneShot(ctx, [&](VkCommandBuffer cmd) {
    imageBarrier(ctx, cmd, t.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width, height, 1};
    vk.CmdCopyBufferToImage(cmd, staging.buffer, t.image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    imageBarrier(ctx, cmd, t.image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                 VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  });
  destroyBuffer(ctx, staging);

  // Bilinear, no mips: glyphs are drawn at the size they were rasterized at.
  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = VK_FILTER_LINEAR;
  si.minFilter = VK_FILTER_LINEAR;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  si.maxLod = 0.0f;
  VK_CHECK(vk.CreateSampler(ctx.device, &si, ctx.hostAllocator, &t.sampler));

  VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, stages, nullptr};
  VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  li.bindingCount = 1;
  li.pBindings = &binding;
  VK_CHECK(vk.CreateDescriptorSetLayout(ctx.device, &li, ctx.hostAllocator, &t.setLayout));

  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
  VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pi.maxSets = 1;
  pi.poolSizeCount = 1;
  pi.pPoolSizes = &size;
  VK_CHECK(vk.CreateDescriptorPool(ctx.device, &pi, ctx.hostAllocator, &t.pool));

  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = t.pool;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &t.setLayout;
  VK_CHECK(vk.AllocateDescriptorSets(ctx.device, &ai, &t.set));

  VkDescriptorImageInfo ii{t.sampler, t.image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = t.set;
  w.dstBinding = 0;
  w.descriptorCount = 1;
  w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  w.pImageInfo = &ii;
  vk.UpdateDescriptorSets(ctx.device, 1, &w, 0, nullptr);
  return t;
}

void destroyTexture(const Context& ctx, Texture& t) {
  if (t.pool) ctx.vk.DestroyDescriptorPool(ctx.device, t.pool, ctx.hostAllocator);  // frees the set
  if (t.setLayout) ctx.vk.DestroyDescriptorSetLayout(ctx.device, t.setLayout, ctx.hostAllocator);
  if (t.sampler) ctx.vk.DestroySampler(ctx.device, t.sampler, ctx.hostAllocator);
  destroyImage(ctx, t.image);
  t = Texture{};
}

}  // namespace meshtext
