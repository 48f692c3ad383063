// Loads ontology files with the OWL API (the library Protégé loads and saves files with) and
// prints, per file, its SWRL rules, how many of them lost their body or head, its axiom count
// and how many triples the parser left unparsed. With --save DIR it also saves the first file as the OWL API does, as DIR/owlapi.owl
// (RDF/XML) and DIR/owlapi.ttl (Turtle), for reading back. Each --map IRI FILE makes an
// owl:imports of the ontology IRI read FILE (Protégé's "resolve missing import" from a file), so
// that nothing is fetched from the network; --catalog FILE reads those mappings from an OASIS XML
// catalog as Protégé does (catalog-v001.xml: each <uri name="IRI" uri="FILE"/>, FILE relative to
// the catalog). With --require-dl, also prints "dl N", the number of OWL 2 DL profile violations
// of the file and its imports (SWRL rules aside, which OWL 2 DL does not cover), each on stderr.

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
import javax.xml.parsers.DocumentBuilderFactory;
import org.semanticweb.owlapi.profiles.OWL2DLProfile;
import org.semanticweb.owlapi.profiles.OWLProfileViolation;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

public class LoadSwrlRules {
  public static void main(String[] args) throws Exception {
    String saveDir = null;
    boolean requireDl = false;
    List<SimpleIRIMapper> mappers = new ArrayList<>();
    int first = 0;
    while (first < args.length && args[first].startsWith("--")) {
      if (args[first].equals("--save") && first + 1 < args.length) {
        saveDir = args[first + 1];
        first += 2;
      } else if (args[first].equals("--require-dl")) {
        requireDl = true;
        first += 1;
      } else if (args[first].equals("--catalog") && first + 1 < args.length) {
        File catalog = new File(args[first + 1]);
        DocumentBuilderFactory factory = DocumentBuilderFactory.newInstance();
        factory.setNamespaceAware(true);
        NodeList uris = factory.newDocumentBuilder().parse(catalog)
            .getElementsByTagNameNS("urn:oasis:names:tc:entity:xmlns:xml:catalog", "uri");
        for (int k = 0; k < uris.getLength(); ++k) {
          Element uri = (Element) uris.item(k);
          mappers.add(new SimpleIRIMapper(IRI.create(uri.getAttribute("name")),
              IRI.create(new File(catalog.getParentFile(), uri.getAttribute("uri")))));
        }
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
      String dl = "";
      if (requireDl) {
        // OWL 2 DL has no SWRL: a copy without the rules is what the profile is checked on.
        OWLOntologyManager without = OWLManager.createOWLOntologyManager();
        OWLOntology copy = without.createOntology();
        ontology.importsClosure().flatMap(o -> o.axioms())
            .filter(a -> !a.isOfType(AxiomType.SWRL_RULE)).forEach(a -> without.addAxiom(copy, a));
        List<OWLProfileViolation> violations = new OWL2DLProfile().checkOntology(copy).getViolations();
        for (OWLProfileViolation v : violations) System.err.println(args[i] + ": not OWL 2 DL: " + v);
        dl = " dl " + violations.size();
      }
      System.out.println("rules " + rules + " empty " + empty + " axioms "
          + ontology.getAxiomCount() + " unparsed " + unparsed + dl);
      if (saveDir != null && i == first) {
        manager.saveOntology(ontology, new RDFXMLDocumentFormat(),
            IRI.create(new File(saveDir, "owlapi.owl")));
        manager.saveOntology(ontology, new TurtleDocumentFormat(),
            IRI.create(new File(saveDir, "owlapi.ttl")));
      }
    }
  }
}
