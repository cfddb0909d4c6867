#pragma once
// The PEGTL grammar of the scene language. Rules are empty structs; what they build is in
// actions.hpp (and actions_expression.hpp) and what they say when they fail is in errors.hpp
// (every rule that can raise has a message there, or the build fails). Tokens are in
// rules_lexical.hpp, expressions and arguments in rules_expression.hpp.
//
// Conventions, so the grammar can grow without surprises:
// - Every token rule is preceded by `skip` in its sequence, outside any must<>, so a must<>
//   that fails points at the offending token, not at the white space before it.
// - Once a statement's keyword has matched, everything after it is must<> or a loop whose
//   only way out is success or a raise: statements never backtrack, so actions that run on a
//   part of a statement (its numbers, its name, its `{`) are never undone. The exceptions
//   only look ahead or give back words that have no action: a Boolean keyword is a braced
//   block only if `{` follows (at<>), and `else` is taken for `else if` only if `if` follows.
//   Inside expressions, an operator (which has an action) is always followed by must<>.
// - Recursion goes through braced blocks, each `{` counted against maxBlockNesting, and
//   through expressions, each `(`, unary operator and `^` counted against
//   maxExpressionNesting (parse_state.hpp), so no input can overflow the stack.
// - Each statement position is wrapped in recover_statement (recovery.hpp): an error there is
//   recorded and parsing resumes at the next statement, so one run reports every error.

#include "grammar/ast.hpp"
#include "grammar/keyword_table.hpp"
#include "grammar/recovery.hpp"
#include "grammar/rules_expression.hpp"
#include "grammar/rules_lexical.hpp"

#include <tao/pegtl.hpp>

#include <cstddef>
#include <type_traits>
#include <utility>

namespace hillray::grammar {

struct statement;

// ---- Braced blocks of statements ----------------------------------------------------------

// `{`, statements, `}`. Owner is the statement the block belongs to (a tag type), so actions
// and messages can tell a def's block from a repeat's.
template <typename Owner>
struct block_open : open_brace_char {};
template <typename Owner>
struct block_close : close_brace_char {};

// End of input inside a block: "`{` opened here is never closed".
struct unclosed_block : pegtl::seq<pegtl::eof, pegtl::raise<unclosed_block>> {};
// Anything at a statement position that is not a statement (an unknown word, a stray number,
// a stray `{`, an `else` without `if`, an unexpected byte).
struct not_a_statement : pegtl::raise<not_a_statement> {};
// `}` at the top level.
struct unmatched_close_brace
    : pegtl::seq<pegtl::at<close_brace_char>, pegtl::raise<unmatched_close_brace>> {};

struct block_item
    : pegtl::sor<unclosed_block, recover_statement<pegtl::sor<statement, not_a_statement>>> {};

template <typename Owner>
struct block : pegtl::seq<pegtl::must<block_open<Owner>>, skip,
                          pegtl::until<block_close<Owner>, block_item, skip>> {};

// ---- keyword n1 .. nk ---------------------------------------------------------------------

// A distinct rule per keyword (so its error message can name the keyword) that contains
// argument_value as a sub-rule (so its actions run).
template <ast::Keyword K>
struct argument : pegtl::seq<argument_value> {};

// k = the keyword's arity; a list (arity -1, `parameters`) takes every argument that follows.
template <ast::Keyword K>
using command_arguments = std::conditional_t<
    (ast::keywordTableEntry(K).arity >= 0),
    pegtl::rep<static_cast<unsigned>(ast::keywordTableEntry(K).arity >= 0
                                         ? ast::keywordTableEntry(K).arity
                                         : 0),
               skip, pegtl::must<argument<K>>>,
    pegtl::star<skip, argument<K>>>;

template <ast::Keyword K>
struct command : pegtl::seq<keyword_word<K>, command_arguments<K>> {};

namespace detail {
template <typename Indices>
struct all_commands;
template <std::size_t... I>
struct all_commands<std::index_sequence<I...>> {
  using type = pegtl::sor<command<ast::keywordTable[I].keyword>...>;
};
}  // namespace detail

// Any of the statements listed in keywordTable.
struct any_command
    : detail::all_commands<std::make_index_sequence<ast::keywordTable.size()>>::type {};

// ---- def NAME [(a, b)] { statements } -----------------------------------------------------

struct def_keyword : table_word<ast::Word::def> {};
struct definition_name : identifier {};
struct parameter_open : pegtl::one<'('> {};
struct parameter_close : pegtl::one<')'> {};
struct parameter_comma : pegtl::one<','> {};
struct parameter_name : name {};
struct parameter_list
    : pegtl::seq<parameter_open, skip,
                 pegtl::sor<parameter_close,
                            pegtl::seq<pegtl::must<parameter_name>, skip,
                                       pegtl::until<parameter_close, pegtl::must<parameter_comma>,
                                                    skip, pegtl::must<parameter_name>, skip>>>> {};
struct definition_head
    : pegtl::seq<def_keyword, skip, pegtl::must<definition_name>,
                 pegtl::opt<skip, parameter_list>> {};
struct definition : pegtl::seq<definition_head, skip, block<definition>> {};

// ---- use NAME [(1, 2)] --------------------------------------------------------------------

struct use_tag {};
struct use_keyword : table_word<ast::Word::use> {};
struct use_name : identifier {};
struct use_statement : pegtl::seq<use_keyword, skip, pegtl::must<use_name>,
                                  pegtl::opt<skip, expression_list<use_tag>>> {};

// ---- let NAME = EXPR ----------------------------------------------------------------------

struct let_keyword : table_word<ast::Word::let> {};
struct let_name : name {};
struct let_equals : pegtl::one<'='> {};
struct let_value : pegtl::seq<expression> {};
struct let_statement : pegtl::seq<let_keyword, skip, pegtl::must<let_name>, skip,
                                  pegtl::must<let_equals>, operand_skip,
                                  pegtl::must<let_value>> {};

// ---- repeat NAME from A to B [step S] { statements } --------------------------------------

struct repeat_keyword : table_word<ast::Word::repeat> {};
struct repeat_variable : name {};
struct repeat_from : table_word<ast::Word::from> {};
struct repeat_to : table_word<ast::Word::to> {};
struct repeat_step : table_word<ast::Word::step> {};
struct repeat_from_value : pegtl::seq<argument_value> {};
struct repeat_to_value : pegtl::seq<argument_value> {};
struct repeat_step_value : pegtl::seq<argument_value> {};
struct repeat_statement;
struct repeat_statement
    : pegtl::seq<repeat_keyword, skip, pegtl::must<repeat_variable>, skip,
                 pegtl::must<repeat_from>, skip, pegtl::must<repeat_from_value>, skip,
                 pegtl::must<repeat_to>, skip, pegtl::must<repeat_to_value>, skip,
                 pegtl::opt<repeat_step, skip, pegtl::must<repeat_step_value>, skip>,
                 block<repeat_statement>> {};

// ---- if (EXPR) { ... } [else if (EXPR) { ... }]* [else { ... }] ----------------------------

struct if_keyword : table_word<ast::Word::if_> {};
struct else_keyword : table_word<ast::Word::else_> {};
struct else_if_keyword : table_word<ast::Word::if_> {};
struct if_open : pegtl::one<'('> {};
struct if_close : pegtl::one<')'> {};
struct condition : pegtl::seq<expression> {};
struct if_condition : pegtl::seq<pegtl::must<if_open>, operand_skip, pegtl::must<condition>,
                                 operator_skip, pegtl::must<if_close>> {};
struct if_statement;
struct else_tag {};
// `else` gives itself back when no `if` follows (it has no action), for else_clause.
struct else_if_clause : pegtl::seq<skip, else_keyword, skip, else_if_keyword, skip,
                                   if_condition, skip, block<if_statement>> {};
struct else_clause : pegtl::seq<skip, else_keyword, skip, block<else_tag>> {};
struct if_statement
    : pegtl::seq<if_keyword, skip, if_condition, skip, block<if_statement>,
                 pegtl::star<else_if_clause>, pegtl::opt<else_clause>> {};

// ---- include "file", mesh FILE, extrude FILE, makePixmap INDEX FILE -----------------------

struct include_keyword : table_word<ast::Word::include> {};
struct include_path : pegtl::seq<quoted_string> {};
struct include_statement
    : pegtl::seq<include_keyword, skip, pegtl::must<include_path>> {};

struct mesh_keyword : table_word<ast::Word::mesh> {};
struct mesh_path : pegtl::seq<file_name> {};
struct mesh_statement : pegtl::seq<mesh_keyword, skip, pegtl::must<mesh_path>> {};

struct extrude_keyword : table_word<ast::Word::extrude> {};
struct extrude_path : pegtl::seq<file_name> {};
struct extrude_statement : pegtl::seq<extrude_keyword, skip, pegtl::must<extrude_path>> {};

struct pixmap_keyword : table_word<ast::Word::makePixmap> {};
struct pixmap_index : pegtl::seq<argument_value> {};
struct pixmap_path : pegtl::seq<file_name> {};
struct pixmap_statement : pegtl::seq<pixmap_keyword, skip, pegtl::must<pixmap_index>, skip,
                                     pegtl::must<pixmap_path>> {};

struct background_image_keyword : table_word<ast::Word::backgroundImage> {};
struct background_image_path : pegtl::seq<file_name> {};
struct background_image_statement
    : pegtl::seq<background_image_keyword, skip, pegtl::must<background_image_path>> {};

// ---- polyhedron { face nx ny nz bx by bz ... } --------------------------------------------

struct face_argument : pegtl::seq<argument_value> {};
struct polyhedron_face
    : pegtl::seq<table_word<ast::Word::face>, pegtl::rep<6, skip, pegtl::must<face_argument>>> {};
struct unknown_polyhedron_item : pegtl::raise<unknown_polyhedron_item> {};
struct polyhedron_item
    : pegtl::sor<polyhedron_face, unclosed_block, unknown_polyhedron_item> {};
struct polyhedron_keyword : table_word<ast::Word::polyhedron> {};
struct polyhedron_statement;
struct polyhedron_statement
    : pegtl::seq<polyhedron_keyword, skip, pegtl::must<block_open<polyhedron_statement>>, skip,
                 pegtl::until<block_close<polyhedron_statement>, polyhedron_item, skip>> {};

// ---- union { ... }, intersection { ... }, difference { ... } ------------------------------

// The keyword followed by `{` (looked ahead: without it, the keyword is Hill's prefix
// command, in any_command).
template <ast::BooleanOperation Op>
struct boolean_head : pegtl::seq<keyword_word<ast::booleanKeyword(Op)>, skip,
                                 pegtl::at<open_brace_char>> {};
template <ast::BooleanOperation Op>
struct boolean_block : pegtl::seq<boolean_head<Op>, block<boolean_block<Op>>> {};

// ---- camera { eye x y z  look x y z  up x y z  viewAngle deg } ----------------------------

template <ast::CameraField F>
struct camera_argument : pegtl::seq<argument_value> {};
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
struct camera_keyword : table_word<ast::Word::camera> {};
struct camera_statement;
struct camera_statement
    : pegtl::seq<camera_keyword, skip, pegtl::must<block_open<camera_statement>>, skip,
                 pegtl::until<block_close<camera_statement>, camera_item, skip>> {};

// ---- Statements and the program -----------------------------------------------------------

struct statement
    : pegtl::sor<definition, use_statement, camera_statement, let_statement, repeat_statement,
                 if_statement, include_statement, mesh_statement, extrude_statement, pixmap_statement,
                 background_image_statement,
                 polyhedron_statement, boolean_block<ast::BooleanOperation::unionOf>,
                 boolean_block<ast::BooleanOperation::intersectionOf>,
                 boolean_block<ast::BooleanOperation::differenceOf>, any_command> {};

struct top_level_item
    : recover_statement<pegtl::sor<statement, unmatched_close_brace, not_a_statement>> {};
struct program : pegtl::seq<skip, pegtl::until<pegtl::eof, top_level_item, skip>> {};

// ---- A value alone: `-D NAME=VALUE` on the command line -----------------------------------

// One expression, as after `let NAME =`, and nothing else.
struct value_end : pegtl::eof {};
struct value_text
    : pegtl::seq<operand_skip, pegtl::must<let_value>, operator_skip, pegtl::must<value_end>> {};

}  // namespace hillray::grammar
