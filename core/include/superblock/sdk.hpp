// The plugin SDK: everything a block author includes. A block type is one class with a static
// declare() (sdk/declare.hpp) and a SUPERBLOCK_BLOCK(...) line; superblock_add_plugin
// (cmake/SuperblockPlugin.cmake) builds the plugin around it. docs/plugins.md is the guide.
#pragma once

#include "superblock/sdk/block.hpp"        // Block, its call order, InitContext, StepContext
#include "superblock/sdk/codegen.hpp"      // one step law for both modes (accelerator mode)
#include "superblock/sdk/declare.hpp"      // Declaration<T>, SUPERBLOCK_BLOCK
#include "superblock/sdk/error.hpp"        // Error, ErrorCode, Location
#include "superblock/sdk/internal_state.hpp"
#include "superblock/sdk/params.hpp"       // Params, ParamKind, broadcast, commonLength
#include "superblock/sdk/sample_time.hpp"
#include "superblock/sdk/small_product.hpp"
#include "superblock/sdk/step_hints.hpp"   // hints that let the plan skip calls
#include "superblock/sdk/widths.hpp"       // Widths and its helpers
