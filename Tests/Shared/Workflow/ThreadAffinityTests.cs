using MaterialConverter.Model.Options;
using MaterialConverter.Pipeline;
using MaterialConverter.Readers.UnityMaterial;
using MaterialConverter.Workflow;
using NUnit.Framework;

namespace MaterialConverter.Tests.Workflow
{
    /// <summary>Which files a parallel scan may convert on worker threads: all but those a thread-bound host reader reads.</summary>
    [TestFixture]
    public class ThreadAffinityTests
    {
        private sealed class Reader : IUnityMaterialFileReader
        {
            public Reader(bool anyThread)
            {
                ReadsOnAnyThread = anyThread;
            }

            public bool ReadsOnAnyThread { get; }

            public UnityMaterialFile Read(string path) => new UnityMaterialFile(path);
        }

        [TestCase("/p/Assets/Red.mat", false, false)]
        [TestCase("/p/Assets/Red.MAT", false, false)]
        [TestCase("/p/Assets/Red.mat", true, true)]
        [TestCase("/p/Assets/box.obj", false, true)]
        [TestCase("/p/Assets/box.fbx", false, true)]
        [TestCase("/p/Assets/box.gltf", false, true)]
        [TestCase("/p/Assets/notes.txt", false, true)]
        public void GivenAUnityMaterialReader_ThenOnlyItsFilesFollowItsThread(string path, bool readerOnAnyThread, bool expected)
        {
            var runner = new ConversionRunner(new ConversionOptions(), new InMemoryFileSystem()) { UnityMaterials = new Reader(readerOnAnyThread) };
            var converter = new RunnerSourceConverter(new InMemoryFileSystem(), null, new Reader(readerOnAnyThread));

            Assert.That(runner.ConvertsOnAnyThread(path), Is.EqualTo(expected));
            Assert.That(converter.ConvertsOnAnyThread(path), Is.EqualTo(expected), "the session's converter asks the same runner rule");
        }

        [Test]
        public void GivenNoUnityMaterialReader_ThenAMatFileIsReportedOnAnyThread()
        {
            Assert.That(new ConversionRunner(new ConversionOptions(), new InMemoryFileSystem()).ConvertsOnAnyThread("/p/Red.mat"), Is.True,
                "without a reader the file is only reported, which touches no host API");
        }
    }
}
