#pragma once
// Tokens of the scene language: white space and comments, numbers, identifiers, keyword
// words (spelled from keyword_table.hpp), quoted strings and file names. See rules.hpp for
// the conventions every rule follows.

#include "grammar/ast.hpp"
#include "grammar/keyword_table.hpp"

#include <tao/pegtl.hpp>

#include <cstddef>
#include <utility>

namespace hillray::grammar {

namespace pegtl = tao::pegtl;

// ---- White space and comments -------------------------------------------------------------

// `!` to the end of the line; any bytes at all may appear in it.
struct comment : pegtl::seq<pegtl::one<'!'>, pegtl::until<pegtl::eolf>> {};
struct white_space : pegtl::plus<pegtl::space> {};
struct separator : pegtl::sor<white_space, comment> {};
// Zero or more separators: what lies between tokens of statements.
struct skip : pegtl::star<separator> {};

// Inside an expression `!` is also an operator (`!x`, `a != b`), so there comments are:
// - where an operand is expected (after `(`, `,`, `=` or an operator): `!` followed by white
//   space or the end of the line (`!x` is "not x");
// - everywhere else (after an operand): any `!` that is not `!=`.
struct operand_comment
    : pegtl::seq<pegtl::one<'!'>, pegtl::at<pegtl::sor<pegtl::space, pegtl::eof>>,
                 pegtl::until<pegtl::eolf>> {};
struct operand_skip : pegtl::star<pegtl::sor<white_space, operand_comment>> {};
struct operator_comment
    : pegtl::seq<pegtl::one<'!'>, pegtl::not_at<pegtl::one<'='>>, pegtl::until<pegtl::eolf>> {};
struct operator_skip : pegtl::star<pegtl::sor<white_space, operator_comment>> {};

// What may follow a number, name or keyword at statement level: a token ends at white
// space, a brace, a comment or the end of the input.
struct token_end
    : pegtl::at<pegtl::sor<pegtl::space, pegtl::one<'{', '}', '!'>, pegtl::eof>> {};

// ---- Identifiers and words ----------------------------------------------------------------

struct identifier_first : pegtl::alpha {};
struct identifier_rest : pegtl::sor<pegtl::alnum, pegtl::one<'.', '_'>> {};
struct identifier : pegtl::seq<identifier_first, pegtl::star<identifier_rest>> {};

// A keyword is a whole word: `cube` does not match the start of `cubes` or `cube.2`.
template <typename Spelling>
struct word : pegtl::seq<Spelling, pegtl::not_at<identifier_rest>> {};

namespace detail {

template <ast::Keyword K, typename Indices>
struct keyword_string;
template <ast::Keyword K, std::size_t... I>
struct keyword_string<K, std::index_sequence<I...>> {
  using type = pegtl::string<ast::keywordTableEntry(K).spelling[I]...>;
};

template <ast::Word W, typename Indices>
struct word_string;
template <ast::Word W, std::size_t... I>
struct word_string<W, std::index_sequence<I...>> {
  using type = pegtl::string<ast::wordTableEntry(W).spelling[I]...>;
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

template <ast::Word W>
using word_spelling = typename detail::word_string<
    W, std::make_index_sequence<ast::wordTableEntry(W).spelling.size()>>::type;

template <ast::CameraField F>
using camera_field_spelling = typename detail::camera_field_string<
    F, std::make_index_sequence<ast::cameraFieldTableEntry(F).spelling.size()>>::type;

template <ast::Keyword K>
struct keyword_word : word<keyword_spelling<K>> {};
template <ast::Word W>
struct table_word : word<word_spelling<W>> {};

namespace detail {
template <typename KeywordIndices, typename WordIndices>
struct reserved_words;
template <std::size_t... K, std::size_t... W>
struct reserved_words<std::index_sequence<K...>, std::index_sequence<W...>> {
  // Words that are not reserved become pegtl::failure, which never matches.
  using type = pegtl::sor<keyword_word<ast::keywordTable[K].keyword>...,
                          std::conditional_t<ast::wordTable[W].reserved,
                                             table_word<ast::wordTable[W].word>,
                                             pegtl::failure>...>;
};
}  // namespace detail

// Any keyword or reserved word, as a whole word (ast::isReservedWord at compile time).
struct reserved_word
    : detail::reserved_words<std::make_index_sequence<ast::keywordTable.size()>,
                             std::make_index_sequence<ast::wordTable.size()>>::type {};

// A name: an identifier that is not a reserved word.
struct name : pegtl::seq<pegtl::not_at<reserved_word>, identifier> {};

// ---- Numbers ------------------------------------------------------------------------------

// Decimal floats: .7  -3  1e-3  +2  3.  -.5e+2
struct sign : pegtl::one<'+', '-'> {};
struct digits : pegtl::plus<pegtl::digit> {};
struct fraction : pegtl::seq<pegtl::one<'.'>, pegtl::star<pegtl::digit>> {};
struct mantissa
    : pegtl::sor<pegtl::seq<digits, pegtl::opt<fraction>>, pegtl::seq<pegtl::one<'.'>, digits>> {};
struct exponent_part : pegtl::seq<pegtl::one<'e', 'E'>, pegtl::opt<sign>, digits> {};
// A number argument, with its sign: `translate 1 -2 3` is three numbers (Hill's rule).
struct number
    : pegtl::seq<pegtl::opt<sign>, mantissa, pegtl::opt<exponent_part>, token_end> {};
// A number inside an expression has no sign (`-` is an operator there: -2^2 = -(2^2)) and may
// be followed directly by an operator or `)`, but not by a letter, digit or point.
struct unsigned_number
    : pegtl::seq<mantissa, pegtl::opt<exponent_part>, pegtl::not_at<identifier_rest>> {};

// ---- Braces -------------------------------------------------------------------------------

struct open_brace_char : pegtl::one<'{'> {};
struct close_brace_char : pegtl::one<'}'> {};

// ---- File names ---------------------------------------------------------------------------

// "any bytes but a line end"; `\"` is a quote and `\\` a backslash, any other backslash is
// itself (so Windows paths need no doubling).
struct string_open : pegtl::one<'"'> {};
struct string_close : pegtl::one<'"'> {};
struct string_character
    : pegtl::sor<pegtl::seq<pegtl::one<'\\'>, pegtl::one<'"', '\\'>>,
                 pegtl::not_one<'"', '\n', '\r'>> {};
struct string_body : pegtl::star<string_character> {};
struct quoted_string : pegtl::seq<string_open, string_body, pegtl::must<string_close>> {};

// A bare file name (Hill's `mesh pawn.3vn`): any run of bytes up to white space, a brace, a
// comment or a quote. A reserved word is not taken for one (`mesh` then `cube` is a missing
// file name): quote it.
struct bare_file_character
    : pegtl::not_one<' ', '\t', '\n', '\r', '\v', '\f', '{', '}', '!', '"'> {};
struct bare_file_name : pegtl::seq<pegtl::not_at<reserved_word, token_end>,
                                   pegtl::plus<bare_file_character>> {};
struct file_name : pegtl::sor<quoted_string, bare_file_name> {};

}  // namespace hillray::grammar
