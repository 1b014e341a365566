// ASEME/Gaia liveness formulas (docs/liveness.md): one formula per line, `#` comments, blank lines.
// kse parses one line at a time (rule `line`), so one bad line cannot hide errors on the others;
// `liveness` is the whole-file form for tools. Operators are deliberately not given a precedence:
// `expression` accepts any mix, and the facade reports a mix without parentheses as an error that
// shows both readings (the original silently dropped such formulas).
grammar Liveness;

liveness   : (formula? NEWLINE)* formula? EOF ;
line       : formula? EOF ;
formula    : NAME '=' expression? ;
expression : term (op term)* ;
op         : '.' | '|' | '||' ;
term       : primary suffix* ;
suffix     : '*' | '+' | FOREVER ;
primary    : NAME                        # name
           | '(' expression ')'          # group
           | '[' expression ']'          # option
           | '|' term '|' NUMBER         # copies
           ;

FOREVER    : '~' | '\u03C9' ;            // `ω` is the ASEME papers' spelling of `~`
NAME       : [A-Za-z_] [A-Za-z0-9_]* ;
NUMBER     : [0-9]+ ;
NEWLINE    : '\r'? '\n' ;
COMMENT    : '#' ~[\r\n]* -> skip ;
SPACE      : [ \t]+ -> skip ;
