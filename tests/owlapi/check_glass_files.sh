#!/bin/sh
# Experiment One's files load in the OWL API (Protégé's loader) with every SWRL rule intact and
# in the OWL 2 DL profile (SWRL aside), the Turtle and RDF/XML files give the same axioms, and the files the OWL API saves from them (as
# Protégé would) give the bench the same rules and the same conclusions.
# Usage: check_glass_files.sh FAULTBENCH GLASS_ARFF WORK_DIR
set -eu
faultbench=$1 data=$2 work=$3
classpath="/usr/share/java/*"
rm -rf "$work" && mkdir -p "$work/classes" "$work/saved"
"$faultbench" kb glass --data "$data" --out "$work/out" > /dev/null
javac -nowarn -d "$work/classes" -cp "$classpath" "$(dirname "$0")/LoadSwrlRules.java"
result=$(java -cp "$classpath:$work/classes" LoadSwrlRules --require-dl --save "$work/saved" \
  "$work/out/glass.ttl" "$work/out/glass.owl" 2> /dev/null)
echo "$result"
turtle=$(echo "$result" | sed -n 1p)
rdfxml=$(echo "$result" | sed -n 2p)
case "$turtle" in "rules 30 empty 0 "*" dl 0") ;;
  *) echo "glass.ttl: expected 30 whole rules and no OWL 2 DL violation"; exit 1 ;; esac
[ "$turtle" = "$rdfxml" ] || { echo "glass.ttl and glass.owl differ"; exit 1; }
# The bench's own conclusions from its file, then from the OWL API's two saves of it.
summary() { "$faultbench" kb reason "$1" | sed -n 2p | sed 's/ in .*//'; }
expected=$(summary "$work/out/glass.ttl")
echo "$expected"
for saved in "$work/saved/owlapi.owl" "$work/saved/owlapi.ttl"; do
  "$faultbench" kb reason "$saved" | grep -q "30 SWRL rules (30 enabled)" \
    || { echo "$saved: expected 30 enabled SWRL rules"; exit 1; }
  [ "$(summary "$saved")" = "$expected" ] || { echo "$saved: other conclusions"; exit 1; }
done
# With rapper (raptor2-utils), compare the triples themselves: the bench's file and the OWL API's
# save of it hold the same triples, blank node labels aside.
if command -v rapper > /dev/null; then
  triples() { rapper -q -i "$1" -o ntriples "$2" | sed 's/_:[A-Za-z0-9]*/_:b/g' | sort; }
  triples turtle "$work/out/glass.ttl" > "$work/ours.nt"
  triples rdfxml "$work/saved/owlapi.owl" > "$work/owlapi.nt"
  cmp -s "$work/ours.nt" "$work/owlapi.nt" || { echo "the OWL API saved other triples"; exit 1; }
  echo "same $(wc -l < "$work/ours.nt") triples as the OWL API writes"
fi
