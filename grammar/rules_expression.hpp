#pragma once
// Expressions and arguments. An argument (of a command, camera setting, face, repeat bound or
// pixmap index) is a number, a name, a call glued to its name (`sqrt(2)`) or a parenthesised
// expression; inside parentheses (and after `let NAME =`, in `if (...)` and in argument
// lists) full expressions, loosest first:
//   ||   &&   < <= > >= == != (not chained)   + -   * /   unary - + !   ^ (right-assoc.)
// so -2^2 = -(2^2) and 2^-1 works. See rules.hpp for the conventions.
//
// Building (actions_expression.hpp): each operand pushes one ast::Expression on
// ParseState::operands; each operator pushes a PendingOperator; the *_tail rule that
// finishes an operation pops them and pushes the result. The recursion points (`(`, a unary
// operator, `^`) count against maxExpressionNesting in their actions, before descending.

#include "grammar/rules_lexical.hpp"

namespace hillray::grammar {

struct expression;
struct unary;

// A right operand: its own rule, so that "expected an expression after `+`" can be said.
template <typename Level>
struct right_operand : pegtl::seq<Level> {};

// ---- Primary expressions ------------------------------------------------------------------

// A name used as a value (an action pushes ast::NameReference).
struct variable_name : pegtl::seq<name> {};
// A keyword where a value is expected: "`cube` is a keyword".
struct keyword_as_name : pegtl::seq<pegtl::at<reserved_word>, pegtl::raise<keyword_as_name>> {};

// `(` a, b, ... `)` after a call's name or `use NAME`. Tag tells a call's from a use's.
template <typename Tag>
struct list_open : pegtl::one<'('> {};
template <typename Tag>
struct list_close : pegtl::one<')'> {};
template <typename Tag>
struct list_comma : pegtl::one<','> {};
template <typename Tag>
struct list_item : pegtl::seq<expression> {};
template <typename Tag>
struct expression_list
    : pegtl::seq<list_open<Tag>, operand_skip,
                 pegtl::sor<list_close<Tag>,
                            pegtl::seq<pegtl::must<list_item<Tag>>, operator_skip,
                                       pegtl::until<list_close<Tag>, pegtl::must<list_comma<Tag>>,
                                                    operand_skip, pegtl::must<list_item<Tag>>,
                                                    operator_skip>>>> {};

struct call_tag {};
// name or name(args): inside an expression the `(` may follow after white space.
struct name_or_call
    : pegtl::seq<variable_name, pegtl::opt<operator_skip, expression_list<call_tag>>> {};

struct paren_open : pegtl::one<'('> {};
struct paren_close : pegtl::one<')'> {};
struct parenthesised : pegtl::seq<paren_open, operand_skip, pegtl::must<expression>,
                                  operator_skip, pegtl::must<paren_close>> {};

struct primary : pegtl::sor<unsigned_number, name_or_call, parenthesised, keyword_as_name> {};

// ---- Operators ----------------------------------------------------------------------------

// `!` but not `!=` (an operand comment, `! ...`, was skipped before we get here).
struct unary_operator
    : pegtl::sor<pegtl::one<'-', '+'>, pegtl::seq<pegtl::one<'!'>, pegtl::not_at<pegtl::one<'='>>>> {};
struct power_operator : pegtl::one<'^'> {};
struct product_operator : pegtl::one<'*', '/'> {};
struct sum_operator : pegtl::one<'+', '-'> {};
struct comparison_operator
    : pegtl::sor<pegtl::string<'<', '='>, pegtl::string<'>', '='>, pegtl::string<'=', '='>,
                 pegtl::string<'!', '='>, pegtl::one<'<', '>'>> {};
struct and_operator : pegtl::string<'&', '&'> {};
struct or_operator : pegtl::string<'|', '|'> {};

// ---- Levels -------------------------------------------------------------------------------

struct prefixed : pegtl::seq<unary_operator, operand_skip, pegtl::must<right_operand<unary>>> {};
// The right operand of `^` is a unary expression: 2^-1, and 2^3^2 = 2^(3^2).
struct power_tail : pegtl::seq<operator_skip, power_operator, operand_skip,
                               pegtl::must<right_operand<unary>>> {};
struct power : pegtl::seq<primary, pegtl::opt<power_tail>> {};
struct unary : pegtl::sor<prefixed, power> {};

// A left-associative level: Operand (op Operand)*; each tail makes one BinaryExpression.
template <typename Operator, typename Operand>
struct binary_tail : pegtl::seq<operator_skip, Operator, operand_skip,
                                pegtl::must<right_operand<Operand>>> {};

struct product : pegtl::seq<unary, pegtl::star<binary_tail<product_operator, unary>>> {};
struct sum : pegtl::seq<product, pegtl::star<binary_tail<sum_operator, product>>> {};
struct comparison
    : pegtl::seq<sum, pegtl::opt<binary_tail<comparison_operator, sum>>> {};
struct conjunction
    : pegtl::seq<comparison, pegtl::star<binary_tail<and_operator, comparison>>> {};
struct disjunction
    : pegtl::seq<conjunction, pegtl::star<binary_tail<or_operator, conjunction>>> {};
struct expression : pegtl::seq<disjunction> {};

// ---- Arguments ----------------------------------------------------------------------------

// A name argument, or a call glued to its name: `translate a 0 0`, `scale sqrt(2) 1 1`. It
// must end where a token ends (so `translate a+1 0 0` is an error, not `a` and `+1`); the
// lookahead runs no action, so a name that turns out not to be an argument leaves nothing.
struct name_argument
    : pegtl::seq<pegtl::at<identifier, pegtl::sor<token_end, pegtl::one<'('>>>, variable_name,
                 pegtl::opt<expression_list<call_tag>>> {};
struct argument_value : pegtl::sor<number, name_argument, parenthesised> {};

}  // namespace hillray::grammar
