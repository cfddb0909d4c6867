#pragma once
// The PEGTL grammar of the scene language. Rules are empty structs; what they build is in
// actions.hpp and what they say when they fail is in errors.hpp (every rule that can raise has
// a message there, or the build fails).
//
// Conventions, so the grammar can grow without surprises:
// - Every token rule is preceded by `skip` in its sequence, outside any must<>, so a must<>
//   that fails points at the offending token, not at the white space before it.
// - Once a statement's keyword has matched, everything after it is must<> or a loop whose
//   only way out is success or a raise: statements never backtrack, so actions that run on a
//   part of a statement (its numbers, its name, its `{`) are never undone.
// - The only recursion is through braced blocks, and each `{` is counted against
//   maxBlockNesting (actions.hpp), so no input can overflow the stack.

#include "grammar/ast.hpp"
#include "grammar/keyword_table.hpp"

#include <tao/pegtl.hpp>

#include <cstddef>
#include <utility>

namespace hillray::grammar {

namespace pegtl = tao::pegtl;

// ---- Lexical ----------------------------------------------------------------------------

// `!` to the end of the line; any bytes at all may appear in it.
struct comment : pegtl::seq<pegtl::one<'!'>, pegtl::until<pegtl::eolf>> {};
struct white_space : pegtl::plus<pegtl::space> {};
struct separator : pegtl::sor<white_space, comment> {};
// Zero or more separators: what lies between tokens.
struct skip : pegtl::star<separator> {};

// What may follow a number or keyword: a token ends at white space, a brace, a comment or
// the end of the input.
struct token_end
    : pegtl::at<pegtl::sor<pegtl::space, pegtl::one<'{', '}', '!'>, pegtl::eof>> {};

struct identifier_first : pegtl::alpha {};
struct identifier_rest : pegtl::sor<pegtl::alnum, pegtl::one<'.', '_'>> {};
struct identifier : pegtl::seq<identifier_first, pegtl::star<identifier_rest>> {};

// A keyword is a whole word: `cube` does not match the start of `cubes` or `cube.2`.
template <typename Spelling>
struct word : pegtl::seq<Spelling, pegtl::not_at<identifier_rest>> {};

// Decimal floats: .7  -3  1e-3  +2  3.  -.5e+2
struct sign : pegtl::one<'+', '-'> {};
struct digits : pegtl::plus<pegtl::digit> {};
struct fraction : pegtl::seq<pegtl::one<'.'>, pegtl::star<pegtl::digit>> {};
struct mantissa
    : pegtl::sor<pegtl::seq<digits, pegtl::opt<fraction>>, pegtl::seq<pegtl::one<'.'>, digits>> {};
struct exponent_part : pegtl::seq<pegtl::one<'e', 'E'>, pegtl::opt<sign>, digits> {};
struct number
    : pegtl::seq<pegtl::opt<sign>, mantissa, pegtl::opt<exponent_part>, token_end> {};

struct open_brace_char : pegtl::one<'{'> {};
struct close_brace_char : pegtl::one<'}'> {};

// ---- Spellings from keyword_table.hpp, as PEGTL strings ------------------------------------

namespace detail {

template <ast::Keyword K, typename Indices>
struct keyword_string;
template <ast::Keyword K, std::size_t... I>
struct keyword_string<K, std::index_sequence<I...>> {
  using type = pegtl::string<ast::keywordTableEntry(K).spelling[I]...>;
};

template <ast::CameraField F, typename Indices>
struct camera_field_string;
template <ast::CameraField F, std::size_t... I>
struct camera_field_string<F, std::index_sequence<I...>> {
  using type = pegtl::string<ast::cameraFieldTableEntry(F).spelling[I]...>;
};

}  // namespace detail

template <ast::Keyword K>
using keyword_spelling = typename detail::keyword_string<
    K, std::make_index_sequence<ast::keywordTableEntry(K).spelling.size()>>::type;

template <ast::CameraField F>
using camera_field_spelling = typename detail::camera_field_string<
    F, std::make_index_sequence<ast::cameraFieldTableEntry(F).spelling.size()>>::type;

// ---- Statements ---------------------------------------------------------------------------

struct statement;

// Braced blocks: `{`, statements, `}`. Owner is the statement the block belongs to (a tag
// type), so actions and messages can tell a def's block from a future repeat's.
template <typename Owner>
struct block_open : open_brace_char {};
template <typename Owner>
struct block_close : close_brace_char {};

// End of input inside a block: "`{` opened here is never closed".
struct unclosed_block : pegtl::seq<pegtl::eof, pegtl::raise<unclosed_block>> {};
// Anything at a statement position that is not a statement (an unknown word, a stray number,
// a stray `{`, an unexpected byte).
struct not_a_statement : pegtl::raise<not_a_statement> {};
// `}` at the top level.
struct unmatched_close_brace
    : pegtl::seq<pegtl::at<close_brace_char>, pegtl::raise<unmatched_close_brace>> {};

struct block_item : pegtl::sor<unclosed_block, statement, not_a_statement> {};

template <typename Owner>
struct block : pegtl::seq<pegtl::must<block_open<Owner>>, skip,
                          pegtl::until<block_close<Owner>, block_item, skip>> {};

// keyword n1 .. nk, with k = the keyword's arity.
// A distinct rule per keyword (so its error message can name the keyword) that contains
// `number` as a sub-rule (so number's action runs; deriving from `number` would not do that).
template <ast::Keyword K>
struct argument : pegtl::seq<number> {};
template <ast::Keyword K>
struct command
    : pegtl::seq<word<keyword_spelling<K>>,
                 pegtl::rep<ast::keywordTableEntry(K).arity, skip, pegtl::must<argument<K>>>> {};

namespace detail {
template <typename Indices>
struct all_commands;
template <std::size_t... I>
struct all_commands<std::index_sequence<I...>> {
  using type = pegtl::sor<command<ast::keywordTable[I].keyword>...>;
};
}  // namespace detail

// Any of the fixed-arity statements listed in keyword_table.hpp.
struct any_command
    : detail::all_commands<std::make_index_sequence<ast::keywordTable.size()>>::type {};

// def NAME { statements }
struct def_keyword : word<TAO_PEGTL_STRING("def")> {};
struct definition_name : identifier {};
struct definition_head : pegtl::seq<def_keyword, skip, pegtl::must<definition_name>> {};
struct definition : pegtl::seq<definition_head, skip, block<definition>> {};

// use NAME
struct use_keyword : word<TAO_PEGTL_STRING("use")> {};
struct use_name : identifier {};
struct use_statement : pegtl::seq<use_keyword, skip, pegtl::must<use_name>> {};

// camera { eye x y z  look x y z  up x y z  viewAngle deg }, settings in any order.
template <ast::CameraField F>
struct camera_argument : pegtl::seq<number> {};
template <ast::CameraField F>
struct camera_setting
    : pegtl::seq<word<camera_field_spelling<F>>,
                 pegtl::rep<ast::cameraFieldTableEntry(F).arity, skip,
                            pegtl::must<camera_argument<F>>>> {};
struct unknown_camera_setting : pegtl::raise<unknown_camera_setting> {};
struct camera_item : pegtl::sor<camera_setting<ast::CameraField::eye>,
                                camera_setting<ast::CameraField::look>,
                                camera_setting<ast::CameraField::up>,
                                camera_setting<ast::CameraField::viewAngle>, unclosed_block,
                                unknown_camera_setting> {};
struct camera_keyword : word<TAO_PEGTL_STRING("camera")> {};
struct camera_statement;
struct camera_statement
    : pegtl::seq<camera_keyword, skip, pegtl::must<block_open<camera_statement>>, skip,
                 pegtl::until<block_close<camera_statement>, camera_item, skip>> {};

struct statement : pegtl::sor<definition, use_statement, camera_statement, any_command> {};

// ---- Program ------------------------------------------------------------------------------

struct top_level_item : pegtl::sor<statement, unmatched_close_brace, not_a_statement> {};
struct program : pegtl::seq<skip, pegtl::until<pegtl::eof, top_level_item, skip>> {};

}  // namespace hillray::grammar
