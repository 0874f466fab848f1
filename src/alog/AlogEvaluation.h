// alogeval's work (guide ch. 86): a finished mission's log played through a logic test
// sequence entry by entry, as pMissionEval would have graded it live, plus the sequence
// report of --show_seq.
#pragma once

#include <iosfwd>

#include "AlogReader.h"
#include "LogicSequence.h"

// Feeds `sequence` every entry of a variable it reads (numbers as numbers, the rest as
// strings) until it is evaluated or the log ends. With `verbose`, writes each such entry
// and where the sequence stands after it, between BEGIN/END lines (--verbose).
void evaluateAlog(AlogReader& reader, LogicSequence& sequence, std::ostream* verbose);

// The test structure and where it stands (--show_seq).
void printSequenceReport(std::ostream& os, const LogicSequence& sequence);
