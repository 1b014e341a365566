// Transition expressions `event[condition]/actions` (docs/annotations.md).
// Source of truth only: the parser is generated into the build tree. Precedence is C's, lowest
// first: || && | & (== !=) (< <= > >=) (+ -) (* / %) unary (! -). Every part is optional.
grammar TransExpr;

transExpr : trigger? (LBRACK condition RBRACK)? (DIV actions)? EOF ;

// An event name, or a message P(sender, receiver, content).
trigger : NAME (LPAREN messageArg (COMMA messageArg)* RPAREN)? ;
messageArg : NAME | STRING | INT ;

condition : expr ;

expr
  : LPAREN expr RPAREN                              # parenExpr
  | op=(NOT | MINUS) expr                           # unaryExpr
  | expr op=(STAR | DIV | MOD) expr                 # binaryExpr
  | expr op=(PLUS | MINUS) expr                     # binaryExpr
  | expr op=(LT | LE | GT | GE) expr                # binaryExpr
  | expr op=(EQ | NE) expr                          # binaryExpr
  | expr op=BITAND expr                             # binaryExpr
  | expr op=BITOR expr                              # binaryExpr
  | expr op=AND expr                                # binaryExpr
  | expr op=OR expr                                 # binaryExpr
  | call                                            # callExpr
  | path                                            # nameExpr
  | literal                                         # literalExpr
  ;

call : path LPAREN (expr (COMMA expr)*)? RPAREN ;
path : NAME (DOT NAME)* ;
literal : INT | DOUBLE | STRING | TRUE | FALSE ;

// Actions separated by `;` (a trailing `;` is allowed). `send P(receiver, content)` sends the
// message P(this behavior's role, receiver, content) through the behavior's MessageHub.
actions : action (SEMI action)* SEMI? ;
action
  : TIMEOUT_ACTION DOT NAME DOT INT                  # timeoutAction
  | RAISE NAME                                      # raiseAction
  | SEND NAME LPAREN messageArg COMMA messageArg RPAREN  # sendAction
  | path op=(ASSIGN | PLUS_ASSIGN | MINUS_ASSIGN) expr  # assignAction
  | call                                            # callAction
  ;

TRUE : 'true' ;
FALSE : 'false' ;
RAISE : 'raise' ;
SEND : 'send' ;
TIMEOUT_ACTION : 'TimeoutAction' ;

OR : '||' ;
AND : '&&' ;
BITOR : '|' ;
BITAND : '&' ;
EQ : '==' ;
NE : '!=' ;
LE : '<=' ;
GE : '>=' ;
LT : '<' ;
GT : '>' ;
PLUS_ASSIGN : '+=' ;
MINUS_ASSIGN : '-=' ;
ASSIGN : '=' ;
PLUS : '+' ;
MINUS : '-' ;
STAR : '*' ;
DIV : '/' ;
MOD : '%' ;
NOT : '!' ;
LPAREN : '(' ;
RPAREN : ')' ;
LBRACK : '[' ;
RBRACK : ']' ;
COMMA : ',' ;
SEMI : ';' ;
DOT : '.' ;

// No leading-dot doubles: `TimeoutAction.t.250` must lex `.250` as DOT INT.
DOUBLE : DIGITS '.' DIGITS EXPONENT? | DIGITS EXPONENT ;
INT : DIGITS ;
STRING : '"' ( ~["\\\r\n] | '\\' ~[\r\n] )* '"' ;
NAME : [A-Za-z_] [A-Za-z0-9_]* ;
WS : [ \t\r\n]+ -> skip ;

fragment DIGITS : [0-9]+ ;
fragment EXPONENT : [eE] [+-]? [0-9]+ ;
