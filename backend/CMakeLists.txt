# The emitters read only the IR: they need nothing from the frontend or the knowledge base.
humanav_library(humanav_backend
  SOURCES Emitter.cc EmitContext.cc Lowering.cc StrictLowering.cc StrictTerms.cc StrictAggregates.cc StrictCosts.cc
          StrictShows.cc TextPrinter.cc ManeuverLowering.cc
          ComparisonHeads.cc ChoiceDisjunction.cc TimesProduct.cc MaxintBounds.cc
  DEPS humanav_ir fmt::fmt)
