# `ninja alpha` builds what the Alpha mission (missions/s1_alpha) runs, and the tools
# scripts/alpha.sh reads its log with: the newcomer's first command needs nothing else.
set(ALPHA_MISSION_PROGRAMS MOOSDB pAntler pLogger uSimMarineV22 pMarinePIDV22 pNodeReporter
    pHelmIvP pMissionHash pMissionEval pAutoPoke uMayFinish uPokeDB aloggrep BHV_Waypoint)
add_custom_target(alpha)
add_dependencies(alpha ${ALPHA_MISSION_PROGRAMS})
