// Converts an OWL ontology in Turtle or RDF/XML to OWL/XML or OWL functional syntax with the OWL
// API, for reasoners such as Konclude that read only those. SWRL rules are dropped (Konclude
// ignores their built-ins and would then draw wrong conclusions). A triple the OWL API cannot
// map to an axiom (a malformed list or restriction) or a violation of the OWL 2 DL profile (an
// undeclared entity, a name used as two kinds of entity, a non-simple property where a simple
// one is required) fails the conversion, with each problem printed.
//
// With --require-rl, a violation of the OWL 2 RL profile (the profile the project's own reasoner
// implements) fails it too.
//
// Usage: java -cp CLASSPATH OwlConvert [--functional] [--allow-non-dl] [--require-rl] IN OUT
// Exit codes: 0 converted, 1 the ontology has problems (nothing written), 2 bad usage or I/O.

import java.io.File;
import java.io.FileOutputStream;
import java.io.OutputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.stream.Collectors;
import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.formats.FunctionalSyntaxDocumentFormat;
import org.semanticweb.owlapi.formats.OWLXMLDocumentFormat;
import org.semanticweb.owlapi.io.FileDocumentSource;
import org.semanticweb.owlapi.io.OWLOntologyLoaderMetaData;
import org.semanticweb.owlapi.io.RDFParserMetaData;
import org.semanticweb.owlapi.io.RDFTriple;
import org.semanticweb.owlapi.model.AxiomType;
import org.semanticweb.owlapi.model.MissingImportHandlingStrategy;
import org.semanticweb.owlapi.model.OWLDocumentFormat;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyLoaderConfiguration;
import org.semanticweb.owlapi.model.OWLOntologyManager;
import org.semanticweb.owlapi.model.SWRLRule;
import org.semanticweb.owlapi.profiles.OWL2DLProfile;
import org.semanticweb.owlapi.profiles.OWL2RLProfile;
import org.semanticweb.owlapi.profiles.OWLProfileReport;
import org.semanticweb.owlapi.profiles.OWLProfileViolation;

public final class OwlConvert {
  private OwlConvert() {}

  public static void main(String[] args) {
    boolean functional = false;
    boolean allowNonDl = false;
    boolean requireRl = false;
    List<String> files = new ArrayList<>();
    for (String a : args) {
      if (a.equals("--functional")) {
        functional = true;
      } else if (a.equals("--allow-non-dl")) {
        allowNonDl = true;
      } else if (a.equals("--require-rl")) {
        requireRl = true;
      } else if (a.startsWith("--")) {
        usage("unknown option " + a);
      } else {
        files.add(a);
      }
    }
    if (files.size() != 2)
      usage("expected IN and OUT");
    try {
      System.exit(convert(
          new File(files.get(0)), new File(files.get(1)), functional, allowNonDl, requireRl));
    } catch (Exception e) {
      System.err.println(files.get(0) + ": " + e.getMessage());
      System.exit(2);
    }
  }

  private static void usage(String why) {
    System.err.println("OwlConvert: " + why);
    System.err.println("usage: OwlConvert [--functional] [--allow-non-dl] [--require-rl] IN OUT");
    System.exit(2);
  }

  private static int convert(File in, File out, boolean functional, boolean allowNonDl,
      boolean requireRl) throws Exception {
    OWLOntologyManager manager = OWLManager.createOWLOntologyManager();
    // Lenient parsing (the OWL API's strict mode cannot read SWRL rules); an entity used without
    // a declaration is then caught by the OWL 2 DL profile check below. Imports are never
    // fetched: the bench's ontologies are self-contained and this runs offline.
    OWLOntologyLoaderConfiguration config =
        new OWLOntologyLoaderConfiguration().setMissingImportHandlingStrategy(
            MissingImportHandlingStrategy.SILENT);
    OWLOntology ontology =
        manager.loadOntologyFromOntologyDocument(new FileDocumentSource(in), config);

    int problems = 0;
    OWLDocumentFormat format = manager.getOntologyFormat(ontology);
    if (format != null && format.getOntologyLoaderMetaData().isPresent()) {
      OWLOntologyLoaderMetaData meta = format.getOntologyLoaderMetaData().get();
      if (meta instanceof RDFParserMetaData) {
        List<RDFTriple> unparsed =
            ((RDFParserMetaData) meta).getUnparsedTriples().collect(Collectors.toList());
        for (RDFTriple t : unparsed) {
          System.err.println(in + ": unparsed triple (malformed axiom): " + t);
          ++problems;
        }
      }
    }

    Set<SWRLRule> rules = ontology.axioms(AxiomType.SWRL_RULE).collect(Collectors.toSet());
    if (!rules.isEmpty()) {
      manager.removeAxioms(ontology, rules);
      System.err.println(in + ": dropped " + rules.size() + " SWRL rule(s)");
    }

    OWLProfileReport report = new OWL2DLProfile().checkOntology(ontology);
    if (!allowNonDl) {
      for (OWLProfileViolation v : report.getViolations()) {
        System.err.println(in + ": not OWL 2 DL: " + v);
        ++problems;
      }
    }
    if (requireRl) {
      for (OWLProfileViolation v : new OWL2RLProfile().checkOntology(ontology).getViolations()) {
        System.err.println(in + ": not OWL 2 RL: " + v);
        ++problems;
      }
    }
    if (problems > 0) {
      System.err.println(in + ": " + problems + " problem(s), nothing written");
      return 1;
    }

    OWLDocumentFormat target =
        functional ? new FunctionalSyntaxDocumentFormat() : new OWLXMLDocumentFormat();
    if (format != null && format.isPrefixOWLDocumentFormat()
        && target.isPrefixOWLDocumentFormat()) {
      target.asPrefixOWLDocumentFormat().copyPrefixesFrom(format.asPrefixOWLDocumentFormat());
    }
    try (OutputStream os = new FileOutputStream(out)) {
      manager.saveOntology(ontology, target, os);
    }
    System.err.println(in + ": " + ontology.getAxiomCount() + " axioms written to " + out
        + (functional ? " (functional syntax)" : " (OWL/XML)"));
    return 0;
  }
}
