# Post-processes ANTLR's generated lexer or parser (-DFILE=... -DCLASS=AspLexer|AspParser) so that
# process start-up does not pay for it: the ATN is deserialized on the first construction (a
# function-local static, thread-safe) instead of by a static initializer in every run, --version
# included; and it is not verified again (verifyATN re-checks what the ANTLR tool generated from
# our grammar, a third of the deserialization's cost). docs/PERFORMANCE.md has the figures.
file(READ "${FILE}" text)
set(before "${text}")
string(REPLACE "${CLASS}::Initializer ${CLASS}::_init;"
       "// humanav: no static initializer; the constructor initializes on first use (grammar/lazy_atn.cmake)."
       text "${text}")
if(CLASS STREQUAL "AspLexer")
  set(base "Lexer")
else()
  set(base "Parser")
endif()
string(REPLACE "${CLASS}::${CLASS}(${INPUT_TYPE} *input) : ${base}(input) {"
       "${CLASS}::${CLASS}(${INPUT_TYPE} *input) : ${base}(input) {\n  static Initializer lazy_init;  // humanav: the ATN on first use"
       text "${text}")
string(REPLACE "  atn::ATNDeserializer deserializer;\n"
       "  atn::ATNDeserializationOptions options;\n  options.setVerifyATN(false);\n  atn::ATNDeserializer deserializer(options);\n"
       text "${text}")
string(FIND "${text}" "static Initializer lazy_init;" constructor)
string(FIND "${text}" "options.setVerifyATN(false);" verify)
string(FIND "${text}" "${CLASS}::Initializer ${CLASS}::_init;" still_static)
if(constructor EQUAL -1 OR verify EQUAL -1 OR NOT still_static EQUAL -1)
  message(FATAL_ERROR "grammar/lazy_atn.cmake: ${FILE} does not look like ANTLR 4.7's output any more")
endif()
file(WRITE "${FILE}" "${text}")
