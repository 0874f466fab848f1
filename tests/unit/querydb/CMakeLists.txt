# uQueryDB (docs/uquerydb.md): the query's verdicts and report, and the app through
# InProcessComms.
moos_unit_test(test_db_query SOURCES test_db_query.cpp LIBS querydb LABELS "unit;querydb")
moos_unit_test(test_uquerydb_app SOURCES test_uquerydb_app.cpp LIBS uquerydb_app
               LABELS "unit;querydb")
