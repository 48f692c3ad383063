#!/usr/bin/env bash
# Checks an OWL ontology with the Konclude OWL 2 DL reasoner, through OwlConvert (Konclude reads
# OWL/XML, not Turtle). Each case builds its input from the ontology, sometimes with a few
# triples appended, and asserts what the converter and Konclude report.
#
# usage: jackal_konclude_test.sh CASE OWL_CONVERT KONCLUDE RDF_REWRITE ONTOLOGY.ttl WORKDIR
set -uo pipefail

if [ $# -ne 6 ]; then
  echo "usage: $0 CASE OWL_CONVERT KONCLUDE RDF_REWRITE ONTOLOGY.ttl WORKDIR" >&2
  exit 2
fi
case_name=$1 owl_convert=$2 konclude=$3 rdf_rewrite=$4 ontology=$5 work=$6/$1
mkdir -p "$work"

fail() {
  echo "FAIL [$case_name]: $*" >&2
  exit 1
}

# The ontology with the Turtle of stdin appended (its prefixes are declared at the top).
variant() {
  cat "$ontology" - >"$work/input.ttl"
}

# Converts input.ttl to input.owx; extra arguments go to the converter. Sets convert_rc.
convert() {
  "$owl_convert" "$@" "$work/input.ttl" "$work/input.owx" >"$work/convert.log" 2>&1
  convert_rc=$?
  cat "$work/convert.log"
}

# Prints "consistent" or "inconsistent" as Konclude reports it for input.owx. With one worker
# Konclude hangs here, so it gets two, and a time limit.
konclude_verdict() {
  timeout 120 "$konclude" consistency -w 2 -i "$work/input.owx" >"$work/konclude.log" 2>&1
  local rc=$?
  [ $rc -eq 124 ] && fail "Konclude did not finish in 120 s"
  [ $rc -eq 0 ] || { cat "$work/konclude.log" >&2; fail "Konclude exited with $rc"; }
  if grep -q "is inconsistent\." "$work/konclude.log"; then
    echo inconsistent
  elif grep -q "is consistent\." "$work/konclude.log"; then
    echo consistent
  else
    cat "$work/konclude.log" >&2
    fail "Konclude gave no verdict"
  fi
}

expect_verdict() {
  [ "$convert_rc" -eq 0 ] || fail "OwlConvert failed (exit $convert_rc)"
  local verdict
  verdict=$(konclude_verdict) || exit 1
  [ "$verdict" = "$1" ] || fail "Konclude says $verdict, expected $1"
  echo "ok [$case_name]: Konclude says $verdict"
}

# Three feedback messages as the bench streams them: one observation individual each.
readings='
jackal:obs_feedback_1 a owl:NamedIndividual , jackal:FeedbackObservation ;
  jackal:is_observation_of jackal:topic_feedback ; jackal:has_stamp_ns 36000000000 ;
  jackal:has_feedback_r_m_temperature "31.5"^^xsd:double ; jackal:has_feedback_r_current "2.25"^^xsd:double .
jackal:obs_feedback_2 a owl:NamedIndividual , jackal:FeedbackObservation ;
  jackal:is_observation_of jackal:topic_feedback ; jackal:has_stamp_ns 36020000000 ;
  jackal:has_feedback_r_m_temperature "31.75"^^xsd:double ; jackal:has_feedback_r_current "2.5"^^xsd:double .
jackal:obs_feedback_3 a owl:NamedIndividual , jackal:FeedbackObservation ;
  jackal:is_observation_of jackal:topic_feedback ; jackal:has_stamp_ns 36040000000 ;
  jackal:has_feedback_r_m_temperature "32.0"^^xsd:double ; jackal:has_feedback_r_current "2.75"^^xsd:double .
'

case "$case_name" in
  ontology_consistent)
    variant </dev/null
    convert --require-rl
    expect_verdict consistent
    ;;
  rdfxml_as_the_bench_writes_it)
    # The store's RDF/XML writer (Raptor) must give the OWL API the very axioms of the Turtle:
    # both are written in functional syntax and compared, prefix declarations aside.
    "$rdf_rewrite" "$ontology" "$work/written.owl" || fail "rdf_rewrite failed"
    "$owl_convert" --functional "$ontology" "$work/from_turtle.ofn" || fail "OwlConvert failed"
    "$owl_convert" --functional --require-rl "$work/written.owl" "$work/from_rdfxml.ofn" ||
      fail "OwlConvert failed on the bench's RDF/XML"
    diff <(grep -v '^Prefix' "$work/from_turtle.ofn") <(grep -v '^Prefix' "$work/from_rdfxml.ofn") ||
      fail "the bench's RDF/XML holds other axioms than the Turtle"
    "$owl_convert" "$work/written.owl" "$work/input.owx"
    convert_rc=$?
    expect_verdict consistent
    ;;
  disjoint_classes_clash)
    # A wheel that is also a motor: Wheel and Motor are disjoint.
    echo 'jackal:front_left_wheel a jackal:Motor .' | variant
    convert
    expect_verdict inconsistent
    ;;
  domain_clash)
    # A reading put on the lidar: the property's domain makes it an observation, and components
    # and observations are disjoint.
    echo 'jackal:lidar jackal:has_feedback_l_current "3.0"^^xsd:double .' | variant
    convert
    expect_verdict inconsistent
    ;;
  streamed_readings_consistent)
    echo "$readings" | variant
    convert --require-rl
    expect_verdict consistent
    ;;
  two_values_of_one_reading)
    # One message cannot carry two motor temperatures: the reading property is functional.
    { echo "$readings"
      echo 'jackal:obs_feedback_2 jackal:has_feedback_r_m_temperature "40.0"^^xsd:double .'; } | variant
    convert
    expect_verdict inconsistent
    ;;
  swrl_rules_dropped)
    # A rule with a built-in: Konclude would ignore the built-in and conclude wrongly, so the
    # converter drops the rule, and what is left is the consistent ontology.
    cat <<'TTL' | variant
@prefix swrl: <http://www.w3.org/2003/11/swrl#> .
@prefix swrlb: <http://www.w3.org/2003/11/swrlb#> .
jackal:o a swrl:Variable . jackal:t a swrl:Variable .
[] a swrl:Imp ;
  swrl:body ( [ a swrl:ClassAtom ; swrl:classPredicate jackal:FeedbackObservation ; swrl:argument1 jackal:o ]
              [ a swrl:DatavaluedPropertyAtom ; swrl:propertyPredicate jackal:has_feedback_r_m_temperature ;
                swrl:argument1 jackal:o ; swrl:argument2 jackal:t ]
              [ a swrl:BuiltinAtom ; swrl:builtin swrlb:greaterThan ; swrl:arguments ( jackal:t "60.0"^^xsd:double ) ] ) ;
  swrl:head ( [ a swrl:IndividualPropertyAtom ; swrl:propertyPredicate jackal:indicates_state ;
                swrl:argument1 jackal:o ; swrl:argument2 jackal:right_motor_Degraded ] ) .
TTL
    convert --require-rl
    grep -q "dropped 1 SWRL rule" "$work/convert.log" || fail "the SWRL rule was not dropped"
    grep -qE "<DLSafeRule|<Variable" "$work/input.owx" && fail "the OWL/XML still holds the rule"
    expect_verdict consistent
    ;;
  undeclared_entity_rejected)
    echo 'jackal:front_left_wheel jackal:is_bolted_to jackal:rear_left_wheel .' | variant
    convert
    [ "$convert_rc" -eq 1 ] || fail "OwlConvert accepted an undeclared property (exit $convert_rc)"
    grep -q "undeclared" "$work/convert.log" || fail "OwlConvert did not name the undeclared entity"
    echo "ok [$case_name]: OwlConvert rejects it"
    ;;
  non_rl_axiom_rejected)
    # An existential on the right of subClassOf: OWL 2 DL, but outside OWL 2 RL.
    echo 'jackal:Wheel rdfs:subClassOf [ a owl:Restriction ; owl:onProperty jackal:is_driven_by ;
                                        owl:someValuesFrom jackal:Motor ] .' | variant
    convert --require-rl
    [ "$convert_rc" -eq 1 ] || fail "OwlConvert --require-rl accepted a non-RL axiom"
    grep -q "not OWL 2 RL" "$work/convert.log" || fail "OwlConvert did not report the RL violation"
    echo "ok [$case_name]: OwlConvert --require-rl rejects it"
    ;;
  *)
    echo "unknown case $case_name" >&2
    exit 2
    ;;
esac
