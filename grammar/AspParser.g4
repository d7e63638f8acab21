// One parser for the union of DLV, DLV2/ASP-Core-2 and clingo 5. It parses ONE statement at a
// time (the frontend's scanner cuts the buffer into statements). Alternatives marked "error" are
// deliberate: they match what people and LLMs write by mistake (Prolog, gringo 3) so that the
// builder can say what was meant and what to write instead. The builder checks dialects.
parser grammar AspParser;
options { tokenVocab = AspLexer; }

singleStatement : statement EOF ;

// Directives come first: `#maxint = 10.` is a directive, not a comparison in a head.
statement
  : directive                                                   # directiveStatement
  | CONS body? DOT                                              # constraintStatement
  | head (CONS body?)? DOT                                      # ruleStatement
  | WCONS body? DOT weakWeight?                                 # weakStatement
  | body QUERY                                                  # queryStatement
  | CONS identifier predicateSignature (COMMA predicateSignature)* DOT   # prologDeclaration // error
  ;

// ---------------------------------------------------------------- heads

head
  : disjunction                                                 # disjunctiveHead
  | choice                                                      # choiceHead
  | headAggregate                                               # aggregateHead
  ;

disjunction : headLiteral (disjunctionSeparator headLiteral)* ;
// clingo also reads ',' between head literals as 'or' (`a, b :- c.`); after a condition the comma
// continues the condition (`a : b, c :- d.`), as the loop in conditionList is greedy.
disjunctionSeparator : BAR | SEMICOLON | VEL | COMMA ;
headLiteral : existentials? naf? literal (COLON conditionList?)? ;
existentials : EXISTS variableList ;   // DLV2 `\E X,Y` (refused by the builder)
variableList : VARIABLE (COMMA VARIABLE)* ;

choice : leftGuard? LBRACE choiceElements? RBRACE rightGuard? ;
choiceElements
  : choiceElement (SEMICOLON choiceElement)*                    # choiceElementsSemicolon
  | choiceElement (COMMA choiceElement)+                        # choiceElementsComma  // error: gringo 3
  ;
choiceElement : (classicalAtom | choiceComparison) (COLON conditionList?)? ;
choiceComparison : term comparisonOperator term ;   // clingo: `{X=1; Y<2} = 1`

headAggregate : leftGuard? aggregateFunction LBRACE headAggregateElements? RBRACE rightGuard? ;
headAggregateElements : headAggregateElement (SEMICOLON headAggregateElement)* ;
headAggregateElement : terms? COLON literal (COLON conditionList?)? ;

leftGuard : term comparisonOperator? ;
rightGuard : comparisonOperator? term ;

// ---------------------------------------------------------------- bodies

body : bodyElement (bodySeparator bodyElement)* ;
bodySeparator : COMMA | SEMICOLON ;

bodyElement
  : naf? aggregate                                              # aggregateBodyElement
  | naf? literal (COLON conditionList?)?                        # literalBodyElement
  | BANG                                                        # cutBodyElement  // error: Prolog cut
  ;

// Conditions (of conditional literals and aggregate elements) are comma-separated.
conditionList : conditionLiteral (COMMA conditionLiteral)* ;
conditionLiteral : naf? literal ;

naf
  : NOT NOT                                                     # doubleNegation
  | NOT                                                         # negation
  | PROLOG_NOT                                                  # prologNegation  // error: Prolog \+
  ;

literal
  : classicalAtom                                               # atomLiteral
  | term comparisonOperator term                                # comparisonLiteral
  | term IS term                                                # prologIsLiteral   // error: Prolog is
  | builtinAtom                                                 # builtinLiteral
  | comparisonOperator LPAREN term COMMA term RPAREN            # prefixComparisonLiteral  // DLV `<(X,Y)`
  | TRUE                                                        # trueLiteral
  | FALSE                                                       # falseLiteral
  ;

classicalAtom : MINUS? atomName (LPAREN argumentPool? RPAREN)? ;
// DLV2 also accepts variables and strings as predicate names (`Q.`, `"a b" :- c.`).
atomName : identifier | VARIABLE | STRING ;

builtinAtom
  : builtinName LPAREN terms RPAREN
  ;
builtinName : INT_BUILTIN | SUCC | PREC | MOD_BUILTIN | ABSDIFF | RAND | PLUS | STAR ;

comparisonOperator
  : EQ | EQ2 | NEQ_BANG | NEQ_DIAMOND | LT | LE | GT | GE
  | PROLOG_LE | PROLOG_NE | PROLOG_ARITH_EQ | PROLOG_ARITH_NE   // error: Prolog comparisons
  ;

aggregate
  : leftGuard? aggregateFunction LBRACE aggregateElements? RBRACE rightGuard?   # functionAggregate
  | leftGuard? LBRACE bareAggregateElements? RBRACE rightGuard?                 # bareAggregate
  | leftGuard? aggregateFunction LBRACK gringo3Elements? RBRACK rightGuard?     # gringo3Aggregate // error
  ;
bareAggregateElements
  : bareAggregateElement (SEMICOLON bareAggregateElement)*
  | bareAggregateElement (COMMA bareAggregateElement)+          // error: gringo 3
  ;
bareAggregateElement : naf? classicalAtom (COLON conditionList?)? ;
aggregateFunction : COUNT | SUM | SUM_PLUS | MIN | MAX | TIMES | AVG | EVEN | ODD ;
aggregateElements : aggregateElement (SEMICOLON aggregateElement)* ;
aggregateElement
  : terms (COLON conditionList?)?
  | COLON conditionList?
  ;
gringo3Elements : gringo3Element (COMMA gringo3Element)* ;
gringo3Element : naf? literal (EQ term)? ;

// ---------------------------------------------------------------- weak constraints

weakWeight
  : LBRACK term (AT term)? (COMMA terms)? RBRACK                # weightAtLevel
  | LBRACK term? COLON term? RBRACK                             # weightColonLevel
  ;

// ---------------------------------------------------------------- terms

terms : term (COMMA term)* ;
argumentPool : terms (SEMICOLON terms)* ;

term
  : MINUS term                                                  # unaryMinusTerm
  | TILDE term                                                  # bitNotTerm
  | <assoc=right> term POW term                                 # powerTerm
  | term (STAR | SLASH | BACKSLASH) term                        # multiplicativeTerm
  | term (PLUS | MINUS) term                                    # additiveTerm
  | term AMP term                                               # bitAndTerm
  | term CARET term                                             # bitXorTerm
  | term QUERY term                                             # bitOrTerm
  | term DOTS term                                              # intervalTerm
  | primaryTerm                                                 # simpleTerm
  ;

primaryTerm
  : number                                                      # numberTerm
  | STRING                                                      # stringTerm
  | VARIABLE                                                    # variableTerm
  | ANONYMOUS                                                   # anonymousTerm
  | INF                                                         # infimumTerm
  | SUP                                                         # supremumTerm
  | MAXINT                                                      # maxintTerm
  | identifier (LPAREN argumentPool? RPAREN)?                   # functionTerm
  | (VARIABLE | STRING) LPAREN argumentPool? RPAREN             # dlv2FunctionTerm  // DLV2: F(1), "f"(3)
  | AT identifier (LPAREN argumentPool? RPAREN)?                # externalTerm
  | LPAREN argumentPool? COMMA? RPAREN                          # parenthesizedTerm
  | BAR term BAR                                                # absoluteTerm
  | LBRACK (terms (BAR term)?)? RBRACK                          # listTerm          // error outside DLV
  ;

number : NUMBER | HEX_NUMBER | OCT_NUMBER | BIN_NUMBER ;
identifier : IDENT | VEL | IS ;

// ---------------------------------------------------------------- directives

predicateSignature : MINUS? identifier SLASH NUMBER ;

directive
  : SHOW DOT                                                    # showAllDirective
  | SHOW predicateSignature DOT                                 # showSignatureDirective
  | SHOW term (COLON body?)? DOT                                # showTermDirective
  | CONST identifier EQ term DOT (LBRACK identifier RBRACK)?    # constDirective
  | MAXINT EQ NUMBER DOT                                        # maxintDirective
  | INCLUDE (STRING | LT identifier GT) DOT                     # includeDirective
  | PROGRAM identifier (LPAREN (identifier (COMMA identifier)*)? RPAREN)? DOT  # programDirective
  | EXTERNAL classicalAtom (COLON body?)? DOT (LBRACK term RBRACK)?           # externalDirective
  | (MINIMIZE | MAXIMIZE) LBRACE optimizeElements? RBRACE DOT                  # optimizeDirective
  | HEURISTIC classicalAtom (COLON body?)? DOT LBRACK term (AT term)? COMMA term RBRACK  # heuristicDirective
  | DEFINED predicateSignature DOT                              # definedDirective
  | PROJECT predicateSignature DOT                              # projectSignatureDirective
  | PROJECT classicalAtom (COLON body?)? DOT                    # projectAtomDirective
  | EDGE edgePair (SEMICOLON edgePair)* (COLON body?)? DOT       # edgeDirective
  | (MINIMIZE | MAXIMIZE) LBRACK gringo3Elements? RBRACK DOT    # gringo3OptimizeDirective // error
  | (HIDE | DOMAIN | COMPUTE) (~DOT)* DOT                       # gringo3Directive   // error
  | THEORY (~EOF)*                                              # theoryDirective    // refused
  | HASH_WORD (~EOF)*                                           # unknownDirective   // refused
  ;

optimizeElements : optimizeElement (SEMICOLON optimizeElement)* ;
optimizeElement : term (AT term)? (COMMA terms)? (COLON conditionList?)? ;
edgePair : LPAREN term COMMA term RPAREN ;
