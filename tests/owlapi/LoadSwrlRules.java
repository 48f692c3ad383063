// Loads ontology files with the OWL API (the library Protégé loads and saves files with) and
// prints, per file, its SWRL rules, how many of them lost their body or head, its axiom count
// and how many triples the parser left unparsed. With --save DIR it also saves the first file as the OWL API does, as DIR/owlapi.owl
// (RDF/XML) and DIR/owlapi.ttl (Turtle), for reading back. Each --map IRI FILE makes an
// owl:imports of the ontology IRI read FILE (Protégé's "resolve missing import" from a file), so
// that nothing is fetched from the network.

import java.io.File;
import org.semanticweb.owlapi.apibinding.OWLManager;
import org.semanticweb.owlapi.formats.RDFXMLDocumentFormat;
import org.semanticweb.owlapi.formats.TurtleDocumentFormat;
import org.semanticweb.owlapi.io.RDFParserMetaData;
import org.semanticweb.owlapi.model.AxiomType;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyManager;
import org.semanticweb.owlapi.model.SWRLRule;
import org.semanticweb.owlapi.util.SimpleIRIMapper;
import java.util.ArrayList;
import java.util.List;

public class LoadSwrlRules {
  public static void main(String[] args) throws Exception {
    String saveDir = null;
    List<SimpleIRIMapper> mappers = new ArrayList<>();
    int first = 0;
    while (first < args.length && args[first].startsWith("--")) {
      if (args[first].equals("--save") && first + 1 < args.length) {
        saveDir = args[first + 1];
        first += 2;
      } else if (args[first].equals("--map") && first + 2 < args.length) {
        mappers.add(new SimpleIRIMapper(
            IRI.create(args[first + 1]), IRI.create(new File(args[first + 2]))));
        first += 3;
      } else {
        throw new IllegalArgumentException("unknown option " + args[first]);
      }
    }
    for (int i = first; i < args.length; ++i) {
      OWLOntologyManager manager = OWLManager.createOWLOntologyManager();
      for (SimpleIRIMapper mapper : mappers) manager.getIRIMappers().add(mapper);
      OWLOntology ontology = manager.loadOntologyFromOntologyDocument(new File(args[i]));
      int rules = 0;
      int empty = 0;
      for (SWRLRule rule : ontology.getAxioms(AxiomType.SWRL_RULE)) {
        ++rules;
        if (rule.getBody().isEmpty() || rule.getHead().isEmpty()) ++empty;
      }
      // Triples the parser could not make into axioms, which Protégé would warn about.
      long unparsed = manager.getOntologyFormat(ontology).getOntologyLoaderMetaData()
          .map(m -> m instanceof RDFParserMetaData
              ? ((RDFParserMetaData) m).getUnparsedTriples().count() : 0L)
          .orElse(0L);
      System.out.println("rules " + rules + " empty " + empty + " axioms "
          + ontology.getAxiomCount() + " unparsed " + unparsed);
      if (saveDir != null && i == first) {
        manager.saveOntology(ontology, new RDFXMLDocumentFormat(),
            IRI.create(new File(saveDir, "owlapi.owl")));
        manager.saveOntology(ontology, new TurtleDocumentFormat(),
            IRI.create(new File(saveDir, "owlapi.ttl")));
      }
    }
  }
}
