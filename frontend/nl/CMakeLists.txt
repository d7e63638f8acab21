# The reader: driving directions in English to the Maneuver IR (a compiler of its own; it sits in the
# frontend layer and uses only ir/). Lexer -> ClauseSplitter -> ClauseParser -> IrBuilder; Reader drives.
humanav_library(humanav_nl
  SOURCES Lexer.cc Lexicon.cc ClauseSplitter.cc ClauseParser.cc ClauseAnchors.cc ClauseManeuvers.cc ClauseStops.cc
          IrBuilder.cc Placement.cc Reader.cc
  DEPS humanav_ir fmt::fmt)
