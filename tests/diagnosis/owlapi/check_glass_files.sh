#!/bin/sh
# Experiment One's files load in the OWL API (Protégé's loader) with every SWRL rule intact, and
# the Turtle and RDF/XML files give the same axioms.
# Usage: check_glass_files.sh FAULTBENCH GLASS_ARFF WORK_DIR
set -eu
faultbench=$1 data=$2 work=$3
classpath="/usr/share/java/*"
rm -rf "$work" && mkdir -p "$work/classes"
"$faultbench" kb glass --data "$data" --out "$work/out" > /dev/null
javac -nowarn -d "$work/classes" -cp "$classpath" "$(dirname "$0")/LoadSwrlRules.java"
result=$(java -cp "$classpath:$work/classes" LoadSwrlRules "$work/out/glass.ttl" \
  "$work/out/glass.owl" 2> /dev/null)
echo "$result"
turtle=$(echo "$result" | sed -n 1p)
rdfxml=$(echo "$result" | sed -n 2p)
case "$turtle" in "rules 30 empty 0 "*) ;; *) echo "glass.ttl: expected 30 whole rules"; exit 1 ;; esac
[ "$turtle" = "$rdfxml" ] || { echo "glass.ttl and glass.owl differ"; exit 1; }
