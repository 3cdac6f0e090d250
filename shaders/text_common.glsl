// Declarations shared by the text pipeline's task and mesh shaders: the buffers reached by
// device address (DESIGN.md §2: per-frame buffers exceed descriptor ranges such as
// lavapipe's maxStorageBufferRange) and the push constants.
#ifndef MESHTEXT_TEXT_COMMON_GLSL
#define MESHTEXT_TEXT_COMMON_GLSL

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer CharacterRef { GpuCharacter c[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer RunRef { GpuRun r[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer EntryRef { GpuGlyphEntry e[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer GlyphletRef { GpuGlyphlet g[]; };
layout(buffer_reference, std430, buffer_reference_align = 8) readonly buffer VertexRef { vec2 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer TriangleRef { uint t[]; };

layout(push_constant) uniform PushBlock { TextPush pc; };

// Payload from a task workgroup to its mesh workgroups: the workgroup's first character and
// the exclusive prefix sum of its characters' launched glyphlet counts (prefix[i] = first
// mesh workgroup of character i; prefix[MT_TASK_WORKGROUP_SIZE] = total).
struct TextPayload {
  uint firstCharacter;
  uint prefix[MT_TASK_WORKGROUP_SIZE + 1];
};

#endif
