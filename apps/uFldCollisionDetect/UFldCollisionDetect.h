// uFldCollisionDetect (users guide ch. 97): src/contacts/CollisionDetector behind a MOOS app
// on the shoreside. Node reports go to the detector; while every `condition` holds, each
// iteration rates the encounters that ended and posts the flags, UCD_REPORT,
// VIEW_RANGE_PULSE and the totals. The appcast follows Listing 97.76.
#pragma once

#include <string>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "CollisionDetector.h"
#include "LogicCondition.h"
#include "LogicVariables.h"
#include "MOOSGeodesy.h"

class UFldCollisionDetect : public AppCastingMOOSApp {
 public:
  UFldCollisionDetect();

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();
  bool conditionsHold() const;

  CollisionDetector m_detector;
  CMOOSGeodesy m_geodesy;  // from the mission's LatOrigin/LongOrigin, when it has them
  std::vector<LogicCondition> m_conditions;
  LogicValueMap m_values;  // the conditions' variables as last heard
  bool m_started = false;
  bool m_active = false;
};
