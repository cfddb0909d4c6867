#include "grammar/ast.hpp"

#include "grammar/keyword_table.hpp"

namespace hillray::ast {

const KeywordInfo& keywordInfo(Keyword keyword) { return keywordTableEntry(keyword); }

std::span<const KeywordInfo> allKeywords() { return keywordTable; }

const CameraFieldInfo& cameraFieldInfo(CameraField field) { return cameraFieldTableEntry(field); }

}  // namespace hillray::ast
