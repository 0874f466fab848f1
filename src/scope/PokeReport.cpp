#include "PokeReport.h"

#include "TextTable.h"
#include "ValueText.h"

std::string pokeReport(const std::string& heading, const std::vector<std::string>& vars,
                       const MOOSMSG_LIST& db_state) {
  TextTable table({"VarName", "(S)ource", "(T)ime", "VarValue"});
  for (const std::string& var : vars) {
    const CMOOSMsg* found = nullptr;
    for (const CMOOSMsg& m : db_state)
      if (m.GetKey() == var) found = &m;
    if (!found || found->GetType() == MOOS_NOT_SET)
      table.addRow({var, kVirginText, kVirginText, kVirginText});
    else
      table.addRow({var, found->GetSource(), timeText(found->GetTime()), valueText(*found)});
  }
  return heading + "\n" + table.render("  ");
}
